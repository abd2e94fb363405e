// SPDX-License-Identifier: Apache-2.0
#include "host/stream_scheduler.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace emo::host {

namespace {

// Greedy fill: each queue in turn takes as many whole emotions as fit in `capacity`. Returns
// false if the emotions do not all fit; otherwise writes the queues' first emotions.
bool fill_queues(const std::vector<std::uint32_t>& offsets, std::uint64_t capacity, int queues,
                 std::vector<std::uint32_t>& first_emotion) {
  const std::size_t emotions = offsets.size() - 1;
  std::size_t start = 0;
  for (int q = 0; q < queues; ++q) {
    first_emotion[q] = static_cast<std::uint32_t>(start);
    if (start == emotions) continue;
    // The last boundary whose offset is within capacity of this queue's start.
    const std::uint64_t limit = offsets[start] + capacity;
    const auto after =
        std::upper_bound(offsets.begin() + static_cast<std::ptrdiff_t>(start), offsets.end(), limit,
                         [](std::uint64_t v, std::uint32_t o) { return v < o; });
    start = static_cast<std::size_t>(after - offsets.begin()) - 1;
  }
  first_emotion[queues] = static_cast<std::uint32_t>(emotions);
  return start == emotions;
}

}  // namespace

Schedule make_schedule(const AttentionCycle& cycle, int replicas) {
  if (replicas < 1 || replicas > MaxReplicas)
    throw std::invalid_argument("replicas must be 1 to " + std::to_string(MaxReplicas) + ", not " +
                                std::to_string(replicas));
  if (cycle.contribution_count() >= 0xFFFFFFFFu)
    throw std::invalid_argument("too many contributions in one cycle");
  // The offsets of every emotion boundary, searched in place.
  const std::vector<std::uint32_t>& offsets = cycle.contribution_begins();
  if (const auto e = first_misshapen_emotion(cycle))
    throw std::invalid_argument("emotion " + std::to_string(*e) + " has " +
                                std::to_string(cycle.contribution_count(*e)) +
                                " contributions (1 to 6 allowed)");

  Schedule s;
  s.replicas_ = replicas;
  const int queues = replicas * Lanes;
  s.queue_emotion_begin_.assign(queues + 1, 0);
  const std::uint64_t total = cycle.contribution_count();
  // No queue can hold less than its share or less than the largest emotion; the greedy fill
  // succeeds at most MaxContributionsPerEmotion above the share, so this loop is short.
  std::uint64_t capacity = std::max<std::uint64_t>((total + queues - 1) / queues, 1);
  while (!fill_queues(offsets, capacity, queues, s.queue_emotion_begin_)) ++capacity;

  s.queue_contribution_begin_.resize(queues + 1);
  for (int q = 0; q <= queues; ++q)
    s.queue_contribution_begin_[q] = offsets[s.queue_emotion_begin_[q]];
  s.beat_count_ = 0;
  for (int q = 0; q < queues; ++q)
    s.beat_count_ = std::max(s.beat_count_, queue_end_beat(q, s.queue_contributions(q)));
  return s;
}

std::uint64_t Schedule::largest_queue() const {
  std::uint64_t largest = 0;
  for (int q = 0; q < queue_count(); ++q) largest = std::max(largest, queue_contributions(q));
  return largest;
}

int Schedule::queue_of_emotion(std::size_t emotion) const {
  // The last queue whose first emotion is <= emotion and that is not empty.
  const auto after = std::upper_bound(queue_emotion_begin_.begin(), queue_emotion_begin_.end() - 1,
                                      static_cast<std::uint32_t>(emotion));
  return static_cast<int>(after - queue_emotion_begin_.begin()) - 1;
}

std::uint64_t Schedule::first_beat_of(const AttentionCycle& cycle, std::size_t emotion) const {
  const int q = queue_of_emotion(emotion);
  return queue_beat(q, cycle.first_contribution(emotion) - queue_contribution_begin_[q]);
}

std::vector<QueueCursor> queue_cursors(const AttentionCycle& cycle, const Schedule& schedule) {
  const std::uint32_t* begins = cycle.contribution_begins().data();
  std::vector<QueueCursor> cursors(schedule.queue_count());
  for (int q = 0; q < schedule.queue_count(); ++q) {
    const std::uint32_t e = schedule.queue_first_emotion(q);
    cursors[q] = {begins[e],
                  static_cast<std::uint32_t>(begins[e] + schedule.queue_contributions(q)),
                  begins + e + 1};
  }
  return cursors;
}

BeatEmitter::BeatEmitter(const AttentionCycle& cycle, const Schedule& schedule)
    : cycle_(cycle),
      replicas_(schedule.replicas()),
      beat_count_(schedule.beat_count()),
      cursors_(queue_cursors(cycle, schedule)) {}

// Queue by queue rather than beat by beat: each queue's run of the cycle is then read
// sequentially. Beat-major order reads 14 R distant streams in turn, which at some replica
// counts (3, 4) defeated the hardware prefetcher and cost twice the time.
std::size_t BeatEmitter::emit(Beat* out, std::size_t capacity) {
  const Contribution* contributions = cycle_.contributions().data();
  const std::uint32_t* begins = cycle_.contribution_begins().data();
  const std::uint64_t first_beat = next_beat_;
  const std::uint64_t end_beat = std::min<std::uint64_t>(beat_count_, next_beat_ + capacity);
  if (first_beat == end_beat) return 0;
  for (int r = 0; r < replicas_; ++r) {
    for (int lane = 0; lane < Lanes; ++lane) {
      const std::uint64_t beat = next_beat_of_lane(first_beat, lane);
      if (beat >= end_beat) continue;
      const std::uint64_t visits = (end_beat - beat + Lanes - 1) / Lanes;
      QueueCursor c = cursors_[queue_index(r, lane)];
      const std::uint64_t sending = std::min<std::uint64_t>(visits, c.end - c.next);
      Beat* lane_beat = &out[beat - first_beat];
      for (std::uint64_t i = 0; i < sending; ++i, lane_beat += Lanes) {
        const bool last = c.last();
        Slot s;
        s.valid = true;
        s.first = c.first();
        s.last = last;
        s.tag = static_cast<std::uint16_t>(c.emotion(begins));
        s.c = contributions[c.next];
        lane_beat->slots[r] = s;
        c.advance(last);
      }
      for (std::uint64_t i = sending; i < visits; ++i, lane_beat += Lanes)
        lane_beat->slots[r] = Slot{};
      cursors_[queue_index(r, lane)] = c;
    }
  }
  next_beat_ = end_beat;
  return static_cast<std::size_t>(end_beat - first_beat);
}

std::vector<Beat> emit_all_beats(const AttentionCycle& cycle, const Schedule& schedule) {
  std::vector<Beat> beats(schedule.beat_count());
  BeatEmitter emitter(cycle, schedule);
  emitter.emit(beats.data(), beats.size());
  return beats;
}

ResultMapper::ResultMapper(const AttentionCycle& cycle, const Schedule& schedule) {
  constexpr std::size_t Tags = 65536;
  const std::size_t keys = static_cast<std::size_t>(schedule.replicas()) * Tags;
  const std::size_t emotions = cycle.emotion_count();
  // Replica of every emotion, from the queues' contiguous runs.
  std::vector<std::uint8_t> replica(emotions);
  for (int q = 0; q < schedule.queue_count(); ++q)
    for (std::uint32_t e = schedule.queue_first_emotion(q); e < schedule.queue_first_emotion(q + 1);
         ++e)
      replica[e] = static_cast<std::uint8_t>(q / Lanes);
  auto key_of = [&](std::size_t e) { return replica[e] * Tags + (e & 0xFFFFu); };
  begin_.assign(keys + 1, 0);
  for (std::size_t e = 0; e < emotions; ++e) ++begin_[key_of(e) + 1];
  for (std::size_t k = 0; k < keys; ++k) begin_[k + 1] += begin_[k];
  emotions_.resize(emotions);
  next_.assign(begin_.begin(), begin_.end() - 1);
  for (std::size_t e = 0; e < emotions; ++e)
    emotions_[next_[key_of(e)]++] = static_cast<std::uint32_t>(e);
  // Within one (replica, tag), results leave in the order the emotions' last contributions
  // entered the replica: sort each (short) range by that beat.
  for (std::size_t k = 0; k < keys; ++k)
    if (begin_[k + 1] - begin_[k] > 1)
      std::sort(emotions_.begin() + begin_[k], emotions_.begin() + begin_[k + 1],
                [&](std::uint32_t a, std::uint32_t b) {
                  return schedule.last_beat_of(cycle, a) < schedule.last_beat_of(cycle, b);
                });
  next_.assign(begin_.begin(), begin_.end() - 1);
  outstanding_ = emotions;
}

std::optional<std::uint32_t> ResultMapper::try_resolve(int replica, std::uint16_t tag) {
  const std::size_t key = static_cast<std::size_t>(replica) * 65536 + tag;
  if (replica < 0 || key + 1 >= begin_.size() || next_[key] == begin_[key + 1]) return std::nullopt;
  --outstanding_;
  return emotions_[next_[key]++];
}

std::uint32_t ResultMapper::resolve(int replica, std::uint16_t tag) {
  const std::optional<std::uint32_t> e = try_resolve(replica, tag);
  if (!e)
    throw std::out_of_range("no outstanding emotion with tag " + std::to_string(tag) +
                            " in replica " + std::to_string(replica));
  return *e;
}

}  // namespace emo::host
