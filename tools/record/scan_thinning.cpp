#include "scan_thinning.hpp"

#include "bridge/decode_exact.hpp"
#include "swarmmsg/drone_sense_t.hpp"

namespace swarm::record {

std::optional<std::vector<uint8_t>> thinnedSense(const uint8_t* data, size_t size, int64_t every_ticks) {
  if (every_ticks <= 1) return std::nullopt;
  swarmmsg::drone_sense_t m;
  if (!bridge::decodeExact(data, size, m) || m.tick % every_ticks == 0) return std::nullopt;
  swarmmsg::range_scan_t& s = m.scan;
  s.num_beams = 0;
  s.dir_W.clear();
  s.range_m.clear();
  s.status.clear();
  s.hit_W.clear();
  std::vector<uint8_t> out(static_cast<size_t>(m.getEncodedSize()));
  if (m.encode(out.data(), 0, static_cast<int>(out.size())) < 0) return std::nullopt;
  return out;
}

}  // namespace swarm::record
