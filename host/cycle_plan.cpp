#include "host/cycle_plan.hpp"

#include "core/crc32.hpp"
#include "host/link_stream.hpp"

namespace emo::host {

CyclePlan plan_cycle(const AttentionCycle& cycle, int replicas, std::uint32_t sequence) {
  Schedule schedule = make_schedule(cycle, replicas);
  std::vector<std::uint8_t> stream = pack_stream(cycle, schedule, sequence);
  const std::uint32_t crc = crc32(stream.data(), stream.size());
  ResultMapper results(cycle, schedule);
  return {sequence, std::move(schedule), std::move(stream), crc, std::move(results)};
}

std::array<std::uint32_t, EMO_DESC_WORDS> CyclePlan::descriptor(std::size_t emotions,
                                                                std::uint64_t host_result_base) const {
  std::array<std::uint32_t, EMO_DESC_WORDS> d{};
  d[EMO_DESC_SEQUENCE] = sequence;
  d[EMO_DESC_REPLICAS] = static_cast<std::uint32_t>(schedule.replicas());
  d[EMO_DESC_BEATS] = static_cast<std::uint32_t>(schedule.beat_count());
  d[EMO_DESC_BYTES] = static_cast<std::uint32_t>(stream.size());
  d[EMO_DESC_CRC] = crc;
  d[EMO_DESC_RESULTS] = static_cast<std::uint32_t>(emotions);
  d[EMO_DESC_HOST_LO] = static_cast<std::uint32_t>(host_result_base);
  d[EMO_DESC_HOST_HI] = static_cast<std::uint32_t>(host_result_base >> 32);
  return d;
}

}  // namespace emo::host
