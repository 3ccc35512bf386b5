#include "event_sources.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "bridge/bus.hpp"
#include "bridge/runtime.hpp"

namespace swarm::report {

LogDamage readLogFile(const std::string& path, logio::RunTimeline& timeline) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw std::runtime_error(path + ": no such file");
  // fopen() accepts a directory and then reads nothing: say what it is instead of "empty log".
  if (!std::filesystem::is_regular_file(status)) throw std::runtime_error(path + ": not a regular file");
  const logio::LogPass pass = timeline.read(path);
  if (!pass.open_error.empty()) throw std::runtime_error(pass.open_error);
  const logio::LogReadStats& s = pass.read;
  return LogDamage{s.events, s.bytes, s.corrupt_regions, s.skipped_bytes, s.truncated_tail, pass.damage};
}

ListenResult listenLive(const ListenOptions& options, logio::RunTimeline& timeline, const std::function<void()>& ready) {
  bridge::Bus bus(options.url);
  ListenResult result;
  int64_t last_rx_ns = bridge::monoNowNs();
  bus.subscribeRaw(".*", [&](const lcm::ReceiveBuffer& rbuf, const std::string& channel) {
    ++result.messages;
    last_rx_ns = bridge::monoNowNs();
    timeline.feed(channel, static_cast<const uint8_t*>(rbuf.data), rbuf.data_size, rbuf.recv_utime);
  });
  bridge::installStopHandlers();
  if (ready) ready();
  const int64_t start_ns = bridge::monoNowNs();
  constexpr int64_t kSliceNs = 50'000'000;  // re-check idle and signals every 50 ms
  while (true) {
    bus.handleUntil(bridge::monoNowNs() + kSliceNs, [] { return bridge::stopRequested(); });
    if (bridge::stopRequested()) {
      result.stopped_by_signal = true;
      break;
    }
    const int64_t now = bridge::monoNowNs();
    if (result.messages == 0) {
      if (now - start_ns > static_cast<int64_t>(options.first_message_s * 1e9)) {
        result.nothing_heard = true;
        break;
      }
    } else if (now - last_rx_ns > static_cast<int64_t>(options.until_idle_s * 1e9)) {
      result.idle_timeout = true;
      break;
    }
  }
  bus.drain();  // what already arrived still counts
  return result;
}

}  // namespace swarm::report
