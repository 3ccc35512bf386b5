#include "recorder_ready.hpp"

#include <cmath>

#include "bridge/channels.hpp"
#include "bridge/runtime.hpp"
#include "swarmmsg/recorder_ack_t.hpp"

namespace swarm::launch {

RecorderReady::RecorderReady(const std::string& lcm_url) : bus_(lcm_url, bridge::ReceivePath::kDirect) {
  bus_.subscribe<swarmmsg::recorder_ack_t>(bridge::kRecorderChannel,
                                           [this](const swarmmsg::recorder_ack_t&, const bridge::RxInfo&) {
                                             heard_ = true;
                                             return true;
                                           });
}

bool RecorderReady::await(double max_wait_s) {
  const int64_t until = bridge::monoNowNs() + static_cast<int64_t>(std::llround(max_wait_s * 1e9));
  bus_.handleUntil(until, [this] { return heard_ || bridge::stopRequested(); });
  return heard_;
}

}  // namespace swarm::launch
