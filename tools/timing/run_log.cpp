#include "run_log.hpp"

#include <optional>

#include "bridge/channels.hpp"
#include "common/sequence_tracker.hpp"
#include "log_reader.hpp"
#include "run_decoder.hpp"

namespace swarm::timing {
namespace {

// One SequenceTracker per sequence key (channel, or channel/source for the
// shared affine channel); each arrival's change goes to its publisher.
struct SeqTrack {
  std::map<std::string, SequenceTracker> by_key;
  void observe(const std::string& key, int64_t seq, std::optional<int64_t> tick, PublisherLog& pub) {
    const SequenceCounts d = by_key[key].observeChange(seq, tick);
    pub.seq_gaps += d.lost;
    pub.seq_late += d.late;
    pub.seq_duplicate += d.duplicate;
  }
};

bool simChannelKind(const std::string& kind) {
  return kind == "SENSE" || kind == "TICK" || kind == "EVENT" || kind == "SIM_STATUS" || kind == "RUN_INFO";
}

}  // namespace

RunLog readRunLog(const std::string& path) {
  RunLog out;
  logio::LogReader reader(path);
  logio::RunDecoder dec;
  SeqTrack seqs;
  // Set by the callbacks for the event being fed.
  std::string channel;
  int affine_source = 0;

  dec.on_status = [&](const swarmmsg::agent_status_t& m, int64_t) {
    AgentProcessLog& a = out.agents[{m.agent_id, m.pid}];
    a.agent_id = m.agent_id;
    a.pid = m.pid;
    if (m.state == swarmmsg::agent_status_t::STATE_READY && a.realtime.empty()) a.realtime = m.detail;
    if (m.state == swarmmsg::agent_status_t::STATE_RUNNING) {
      if (!a.first_running) a.first_running = m;
      a.last_running = m;
    }
    if (!a.last || m.wall_utime >= a.last->wall_utime) a.last = m;
  };
  dec.on_sim_status = [&](const swarmmsg::sim_status_t& m, int64_t) {
    if (!out.sim_last || m.wall_utime >= out.sim_last->wall_utime) out.sim_last = m;
  };
  dec.on_tick = [&](const swarmmsg::sim_tick_t& m, int64_t) {
    seqs.observe(channel, m.tick, std::nullopt, out.sim);
    if (!m.running) return;
    ++out.running_ticks;
    if (m.tick == 0 || out.first_tick_wall_us == 0) out.first_tick_wall_us = m.wall_utime;
    out.last_tick_wall_us = m.wall_utime;
  };
  dec.on_sense = [&](const swarmmsg::drone_sense_t& m, int64_t) { seqs.observe(channel, m.tick, std::nullopt, out.sim); };
  dec.on_pose = [&](const swarmmsg::agent_pose_t& m, int64_t) {
    seqs.observe(channel, m.seq, m.tick, out.agent_publishers[m.agent_id]);
  };
  dec.on_command = [&](const swarmmsg::command_t& m, int64_t) {
    seqs.observe(channel, m.seq, m.tick, out.agent_publishers[m.drone_id]);
  };
  dec.on_affine = [&](const swarmmsg::affine_t& m, int64_t) {
    affine_source = m.source_id;
    seqs.observe(channel + "/" + std::to_string(m.source_id), m.seq, m.tick, out.agent_publishers[m.source_id]);
  };

  logio::LogEvent ev;
  while (reader.next(ev)) {
    ++out.events;
    channel = ev.channel;
    affine_source = 0;
    const bool decoded = dec.feed(ev.channel, ev.data.data(), ev.data.size(), ev.log_utime);
    const std::string kind = bridge::channelKind(ev.channel);
    if (kind.empty()) {
      ++out.other_messages;
      continue;
    }
    PublisherLog* pub = nullptr;
    if (simChannelKind(kind)) {
      pub = &out.sim;
    } else if (kind == "AFFINE") {
      if (decoded && affine_source > 0) pub = &out.agent_publishers[affine_source];
    } else if (const auto id = bridge::channelId(ev.channel)) {
      pub = &out.agent_publishers[*id];
    }
    if (!pub) {
      ++(decoded ? out.other_messages : out.unattributed);
      continue;
    }
    ++pub->logged;
    ++pub->per_kind[kind];
  }
  out.damage = reader.damageReport();
  return out;
}

}  // namespace swarm::timing
