#include "log_tail.hpp"

#include <array>
#include <filesystem>

namespace swarm::logio {
namespace {

constexpr uint32_t kSync = 0xEDA1DA01;
constexpr size_t kHeaderBytes = 28;  // sync, event number, utime, channel length, data length (big-endian)

uint32_t be32(const unsigned char* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}

}  // namespace

bool LogTail::update() {
  if (broken_) return false;
  std::error_code ec;
  const uint64_t size = std::filesystem::file_size(path_, ec);
  if (ec) return true;  // not created yet
  if (!in_.is_open()) in_.open(path_, std::ios::binary);
  if (!in_) return true;
  std::array<unsigned char, kHeaderBytes> h;
  std::string channel;
  while (offset_ + kHeaderBytes <= size) {
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(offset_));
    if (!in_.read(reinterpret_cast<char*>(h.data()), kHeaderBytes)) break;
    if (be32(h.data()) != kSync) {
      broken_ = true;
      return false;
    }
    const uint32_t channel_len = be32(h.data() + 20), data_len = be32(h.data() + 24);
    const uint64_t end = offset_ + kHeaderBytes + channel_len + data_len;
    if (end > size) break;  // still being written
    channel.resize(channel_len);
    if (!in_.read(channel.data(), channel_len)) break;
    ++per_channel_[channel];
    ++events_;
    offset_ = end;
  }
  return true;
}

int64_t LogTail::count(const std::string& channel) const {
  const auto it = per_channel_.find(channel);
  return it == per_channel_.end() ? 0 : it->second;
}

}  // namespace swarm::logio
