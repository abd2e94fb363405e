// SPDX-License-Identifier: Apache-2.0
// The host stream scheduler (docs/design.md §5): assigns each emotion of an attention cycle to one
// (replica, lane) queue and emits the processor's input beats from those queues.
//
// Queue q = 14 r + l sends its contributions in beats l, l+14, l+28, ... of replica r, one
// emotion after another, so an emotion's contributions are 14k beats apart and no other emotion
// comes between them in its lane. A queue holding L contributions ends at beat l + 14 (L - 1) and
// the stream ends with the longest queue, so what matters is the largest queue load.
//
// The assignment: each queue takes a contiguous run of the cycle's emotions, and the runs are the
// optimal linear partition (the smallest possible largest load, found by trying loads upward from
// ceil(contributions / queues) with a greedy fill of binary searches over the contribution
// offsets). Its largest load is at most the ideal plus one emotion (6), which on a full-size
// cycle is within 0.05 % of perfect balance; the cost is O(queues x log emotions), independent
// of the cycle's size, and the contiguous runs make emitting beats a sequential read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/attention_cycle.hpp"
#include "core/beat.hpp"

namespace emo::host {

class Schedule {
 public:
  int replicas() const { return replicas_; }
  int queue_count() const { return replicas_ * Lanes; }
  // Queue q is core/beat.hpp's queue_index(replica, lane); its beats are queue_beat(q, k).

  // Queue q sends emotions [queue_first_emotion(q), queue_first_emotion(q + 1)) in order.
  std::uint32_t queue_first_emotion(int q) const { return queue_emotion_begin_[q]; }
  std::uint64_t queue_contributions(int q) const {
    return queue_contribution_begin_[q + 1] - queue_contribution_begin_[q];
  }
  std::uint64_t largest_queue() const;

  // Where emotion e goes (O(log queues)).
  int queue_of_emotion(std::size_t emotion) const;
  int replica_of(std::size_t emotion) const { return queue_of_emotion(emotion) / Lanes; }
  int lane_of(std::size_t emotion) const { return queue_of_emotion(emotion) % Lanes; }
  // The beats carrying the emotion's first and last contributions; `cycle` is the one the
  // schedule was made from.
  std::uint64_t first_beat_of(const AttentionCycle& cycle, std::size_t emotion) const;
  std::uint64_t last_beat_of(const AttentionCycle& cycle, std::size_t emotion) const {
    return first_beat_of(cycle, emotion) + Lanes * (cycle.contribution_count(emotion) - 1);
  }

  std::uint64_t beat_count() const { return beat_count_; }
  std::uint64_t contribution_count() const { return queue_contribution_begin_.back(); }
  // contributions / (beats x R): the fraction of replica slots that carry a contribution.
  double utilization() const {
    return beat_count_ == 0 ? 1.0
                            : static_cast<double>(contribution_count()) /
                                  (static_cast<double>(beat_count_) * replicas_);
  }

 private:
  friend Schedule make_schedule(const AttentionCycle& cycle, int replicas);
  int replicas_ = 1;
  std::vector<std::uint32_t> queue_emotion_begin_;       // queues + 1
  std::vector<std::uint64_t> queue_contribution_begin_;  // queues + 1
  std::uint64_t beat_count_ = 0;
};

// Throws std::invalid_argument unless 1 <= replicas <= MaxReplicas and every emotion has 1 to 6
// contributions.
Schedule make_schedule(const AttentionCycle& cycle, int replicas);

// A queue's place in its run of the cycle while its beats are emitted (unpacked or packed).
struct QueueCursor {
  std::uint32_t next;                // the queue's next contribution (index into the cycle)
  std::uint32_t end;                 // one past its last
  const std::uint32_t* emotion_end;  // where the emotion of `next` ends, in contribution_begins()

  bool done() const { return next == end; }
  // Only while !done():
  bool last() const { return next + 1 == *emotion_end; }
  bool first() const { return next == emotion_end[-1]; }
  // `begins`: the cycle's contribution_begins().data().
  std::uint32_t emotion(const std::uint32_t* begins) const {
    return static_cast<std::uint32_t>(emotion_end - begins - 1);
  }
  // Steps past `next`, whose last() the caller has at hand. Emotions end every few
  // contributions in no pattern a branch predictor could learn, so this is arithmetic.
  void advance(bool was_last) {
    ++next;
    emotion_end += was_last;
  }
};

// Every queue's cursor at the start of its run.
std::vector<QueueCursor> queue_cursors(const AttentionCycle& cycle, const Schedule& schedule);

// Emits the beats of a schedule in order, a buffer at a time, so that a 2 M-contribution stream
// needs no 2 M-beat array (a Beat is 512 bytes). Writes slots [0, R) of each beat and leaves the
// others as the caller set them (value-initialized Beats are invalid there). The cycle and the
// schedule must outlive the emitter.
class BeatEmitter {
 public:
  BeatEmitter(const AttentionCycle& cycle, const Schedule& schedule);
  // Writes up to `capacity` next beats into `out`; returns how many (0 once the stream is done).
  std::size_t emit(Beat* out, std::size_t capacity);
  std::uint64_t next_beat() const { return next_beat_; }
  bool done() const { return next_beat_ == beat_count_; }

 private:
  const AttentionCycle& cycle_;
  int replicas_;
  std::uint64_t beat_count_;
  std::vector<QueueCursor> cursors_;
  std::uint64_t next_beat_ = 0;
};

// Every beat at once, for small cycles and tests.
std::vector<Beat> emit_all_beats(const AttentionCycle& cycle, const Schedule& schedule);

// Maps a result back to its emotion. Results leave each replica in the order their emotions'
// last contributions entered it, and each carries its tag (emotion index mod 65536); among the
// emotions of one replica that share a tag, the k-th result with that tag is the k-th such
// emotion to complete. So resolve() needs no trust in the order of results across replicas or
// across tags.
class ResultMapper {
 public:
  ResultMapper(const AttentionCycle& cycle, const Schedule& schedule);
  // The emotion index of the next outstanding result of `replica` with `tag`; throws
  // std::out_of_range if that replica has no outstanding emotion with that tag.
  std::uint32_t resolve(int replica, std::uint16_t tag);
  // The same, or none where resolve() would throw.
  std::optional<std::uint32_t> try_resolve(int replica, std::uint16_t tag);
  std::size_t outstanding() const { return outstanding_; }

 private:
  // Per (replica, tag): the emotions in completion order, as ranges of one flat array.
  std::vector<std::uint32_t> begin_;
  std::vector<std::uint32_t> next_;
  std::vector<std::uint32_t> emotions_;
  std::size_t outstanding_ = 0;
};

}  // namespace emo::host
