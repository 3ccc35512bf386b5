// LogTail against a log written piece by piece, as a recorder does: whole
// events are counted per channel, a partly written one waits, a file that
// does not exist yet counts nothing, and a bad sync word stops the count.
#include "log_tail.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

using swarm::logio::LogTail;

namespace {

void put32(std::string& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<char>((v >> s) & 0xff));
}

// One LCM log event (28-byte big-endian header, channel, data).
std::string event(const std::string& channel, const std::string& data, uint32_t sync = 0xEDA1DA01) {
  std::string e;
  put32(e, sync);
  for (int i = 0; i < 16; ++i) e.push_back('\0');  // event number and utime: not read
  put32(e, static_cast<uint32_t>(channel.size()));
  put32(e, static_cast<uint32_t>(data.size()));
  return e + channel + data;
}

void append(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::app) << bytes;
}

}  // namespace

TEST(LogTail, CountsWholeEventsPerChannelAsTheFileGrows) {
  const std::string path = (std::filesystem::temp_directory_path() / ("log_tail_" + std::to_string(getpid()))).string();
  std::filesystem::remove(path);
  LogTail tail(path);
  EXPECT_TRUE(tail.update());  // no file yet
  EXPECT_EQ(tail.events(), 0);

  append(path, event("SWARM_POSE_1", "abc") + event("SWARM_TICK", "") + event("SWARM_POSE_1", "defg"));
  ASSERT_TRUE(tail.update());
  EXPECT_EQ(tail.count("SWARM_POSE_1"), 2);
  EXPECT_EQ(tail.count("SWARM_TICK"), 1);
  EXPECT_EQ(tail.count("SWARM_CMD_4"), 0);

  // An event the recorder has written only half of is not counted yet.
  const std::string next = event("SWARM_CMD_4", std::string(1000, 'x'));
  append(path, next.substr(0, 500));
  ASSERT_TRUE(tail.update());
  EXPECT_EQ(tail.count("SWARM_CMD_4"), 0);
  append(path, next.substr(500));
  ASSERT_TRUE(tail.update());
  EXPECT_EQ(tail.count("SWARM_CMD_4"), 1);
  EXPECT_EQ(tail.events(), 4);
  ASSERT_TRUE(tail.update());  // nothing new: nothing counted twice
  EXPECT_EQ(tail.events(), 4);

  // Not an LCM event: the tail stops following, the counts stay.
  append(path, event("SWARM_TICK", "", 0x12345678));
  EXPECT_FALSE(tail.update());
  EXPECT_EQ(tail.count("SWARM_TICK"), 1);
  EXPECT_EQ(tail.events(), 4);
  std::filesystem::remove(path);
}
