#include "run_timeline.hpp"

#include <algorithm>
#include <exception>

#include "bridge/channels.hpp"
#include "bridge/payload_guard.hpp"
#include "swarmmsg/signed_envelope_t.hpp"

namespace swarm::logio {

RunTimeline::RunTimeline() {
  // The decoder's callbacks track the sequences, then hand each message on.
  auto forward = [](const auto& handler, const auto& m, int64_t t) {
    if (handler) handler(m, t);
  };
  decoder_.on_run_info = [this, forward](const swarmmsg::run_info_t& m, int64_t t) { forward(on.on_run_info, m, t); };
  decoder_.on_sense = [this, forward](const swarmmsg::drone_sense_t& m, int64_t t) {
    sequence(*channel_, 0, m.tick, std::nullopt);
    range_scan_bytes_ += m.scan._getEncodedSizeNoHash();
    forward(on.on_sense, m, t);
  };
  decoder_.on_state = [this, forward](const swarmmsg::drone_state_t& m, int64_t t) { forward(on.on_state, m, t); };
  decoder_.on_range = [this, forward](const swarmmsg::range_scan_t& m, int64_t t) { forward(on.on_range, m, t); };
  decoder_.on_pose = [this, forward](const swarmmsg::agent_pose_t& m, int64_t t) {
    sequence(*channel_, 0, m.seq, m.tick);
    forward(on.on_pose, m, t);
  };
  decoder_.on_command = [this, forward](const swarmmsg::command_t& m, int64_t t) {
    sequence(*channel_, 0, m.seq, m.tick);
    forward(on.on_command, m, t);
  };
  decoder_.on_affine = [this, forward](const swarmmsg::affine_t& m, int64_t t) {
    sequence(*channel_ + "/" + std::to_string(m.source_id), m.source_id, m.seq, m.tick);
    forward(on.on_affine, m, t);
  };
  decoder_.on_tick = [this, forward](const swarmmsg::sim_tick_t& m, int64_t t) {
    sequence(*channel_, 0, m.tick, std::nullopt);
    forward(on.on_tick, m, t);
  };
  decoder_.on_status = [this, forward](const swarmmsg::agent_status_t& m, int64_t t) { forward(on.on_status, m, t); };
  decoder_.on_event = [this, forward](const swarmmsg::sim_event_t& m, int64_t t) { forward(on.on_event, m, t); };
  decoder_.on_sim_status = [this, forward](const swarmmsg::sim_status_t& m, int64_t t) {
    forward(on.on_sim_status, m, t);
  };
}

void RunTimeline::sequence(const std::string& key, int source_id, int64_t seq, std::optional<int64_t> tick) {
  auto [it, inserted] = streams_.try_emplace(key);
  if (inserted) {
    it->second.channel = *channel_;
    it->second.source_id = source_id;
  }
  it->second.tracker.observeChange(seq, tick);
}

bool RunTimeline::decode(const std::string& channel, const uint8_t* data, size_t size, int64_t recv_utime) {
  if (!bridge::payloadCountsFit(channel, data, size)) {
    ++guard_.rejected_by_guard;
    return false;
  }
  // Signed channels (LAN runs) carry the usual message inside signed_envelope_t.
  swarmmsg::signed_envelope_t envelope;
  if (isSignedEnvelope(data, size)) {
    const int used = envelope.decode(data, 0, static_cast<int>(size));
    if (used < 0 || static_cast<size_t>(used) != size) {
      ++guard_.bad_envelopes;
      return false;
    }
    ++guard_.unwrapped_envelopes;
    data = envelope.payload.data();
    size = envelope.payload.size();
    if (!bridge::payloadCountsFit(channel, data, size)) {
      ++guard_.rejected_by_guard;
      return false;
    }
  }
  try {
    return decoder_.feed(channel, data, size, recv_utime);
  } catch (const std::exception&) {
    // std::length_error / std::bad_alloc from a garbage count or string length.
    ++guard_.decode_exceptions;
    return false;
  }
}

int64_t RunTimeline::countSize(const std::string& channel, size_t payload_bytes) {
  const int64_t bytes = kLogEventHeaderBytes + static_cast<int64_t>(channel.size() + payload_bytes);
  ChannelSize& s = sizes_[channel];
  ++s.events;
  s.bytes += bytes;
  return bytes;
}

bool RunTimeline::feed(const std::string& channel, const uint8_t* data, size_t size, int64_t recv_utime) {
  ++events_;
  const int64_t bytes = countSize(channel, size);
  channel_ = &channel;
  const bool decoded = decode(channel, data, size, recv_utime);
  channel_ = nullptr;
  if (on_raw) on_raw(channel, bytes, decoded);
  return decoded;
}

LogPass RunTimeline::read(const std::string& path, const std::function<void(double)>& on_progress,
                          const std::function<bool(const std::string&)>& skip) {
  LogPass pass;
  try {
    LogReader reader(path);
    pass.file_bytes = reader.fileSize();
    const int64_t step = std::max<int64_t>(pass.file_bytes / 100, 1);
    int64_t next_report = step;
    LogEvent ev;
    while (reader.next(ev)) {
      if (skip && skip(ev.channel)) {
        ++pass.skipped;
        countSize(ev.channel, ev.data.size());
        continue;
      }
      feed(ev.channel, ev.data.data(), ev.data.size(), ev.log_utime);
      if (on_progress && reader.position() >= next_report) {
        on_progress(static_cast<double>(reader.position()) / static_cast<double>(pass.file_bytes));
        next_report = reader.position() + step;
      }
    }
    pass.read = reader.stats();
    pass.damage = reader.damageReport();
  } catch (const std::exception& e) {
    pass.open_error = e.what();
  }
  if (on_progress && pass.open_error.empty()) on_progress(1.0);
  return pass;
}

std::map<std::string, ChannelSize> RunTimeline::sizesByKind() const {
  std::map<std::string, ChannelSize> out;
  for (const auto& [channel, s] : sizes_) {
    const std::string kind = bridge::channelKind(channel);
    ChannelSize& k = out[kind.empty() ? channel : kind];
    k.events += s.events;
    k.bytes += s.bytes;
  }
  return out;
}

}  // namespace swarm::logio
