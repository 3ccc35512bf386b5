#include "log_drain.hpp"

#include <chrono>
#include <filesystem>
#include <system_error>
#include <thread>

namespace swarm::logio {

LogWait waitOnLog(const std::string& path, double quiet_s, double max_s, const std::function<bool()>& done,
                  double poll_s) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last_change = start;
  std::error_code ec;
  auto last_size = std::filesystem::file_size(path, ec);
  while (true) {
    if (done && done()) return LogWait::kDone;
    const auto now = Clock::now();
    const auto size = std::filesystem::file_size(path, ec);
    if (size != last_size) {
      last_size = size;
      last_change = now;
    } else if (std::chrono::duration<double>(now - last_change).count() >= quiet_s) {
      return LogWait::kSettled;
    }
    if (std::chrono::duration<double>(now - start).count() >= max_s) return LogWait::kTimedOut;
    std::this_thread::sleep_for(std::chrono::duration<double>(poll_s));
  }
}

}  // namespace swarm::logio
