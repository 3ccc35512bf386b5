// Events per channel of an LCM log that is still being written, counted from
// the event headers only and reading just what was appended since the last
// update: the cheap "is everything there yet?" that the log audit polls
// before its one full pass (a full pass over a 35 MB log takes ~0.3 s).
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <string>

namespace swarm::logio {

class LogTail {
 public:
  explicit LogTail(std::string path) : path_(std::move(path)) {}
  /// Counts the whole events appended since the last call (a partly written
  /// event waits for the next). False once the file cannot be followed (a bad
  /// sync word: damaged or not an LCM log); the counts then stop growing.
  bool update();
  int64_t count(const std::string& channel) const;
  int64_t events() const { return events_; }

 private:
  std::string path_;
  std::ifstream in_;
  uint64_t offset_ = 0;  // [byte] start of the first event not yet counted
  bool broken_ = false;
  int64_t events_ = 0;
  std::map<std::string, int64_t> per_channel_;
};

}  // namespace swarm::logio
