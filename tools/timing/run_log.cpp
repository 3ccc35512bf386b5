#include "run_log.hpp"

#include <optional>
#include <stdexcept>

#include "bridge/channels.hpp"
#include "common/sequence_tracker.hpp"
#include "run_timeline.hpp"

namespace swarm::timing {
namespace {

bool simChannelKind(const std::string& kind) {
  return kind == "SENSE" || kind == "TICK" || kind == "EVENT" || kind == "SIM_STATUS" || kind == "RUN_INFO";
}

}  // namespace

RunLog readRunLog(const std::string& path) {
  RunLog out;
  logio::RunTimeline timeline;
  logio::RunHandlers& dec = timeline.on;
  int affine_source = 0;  // set by on_affine for the event being read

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
    if (!m.running) return;
    ++out.running_ticks;
    if (m.tick == 0 || out.first_tick_wall_us == 0) out.first_tick_wall_us = m.wall_utime;
    out.last_tick_wall_us = m.wall_utime;
  };
  dec.on_affine = [&](const swarmmsg::affine_t& m, int64_t) { affine_source = m.source_id; };
  // Who published each event: the simulator, an agent by channel suffix, or
  // (SWARM_AFFINE) the source_id inside the message.
  timeline.on_raw = [&](const std::string& channel, int64_t, bool decoded) {
    ++out.events;
    const std::string kind = bridge::channelKind(channel);
    const int source = affine_source;
    affine_source = 0;
    if (kind.empty()) {
      ++out.other_messages;
      return;
    }
    PublisherLog* pub = nullptr;
    if (simChannelKind(kind)) {
      pub = &out.sim;
    } else if (kind == "AFFINE") {
      if (decoded && source > 0) pub = &out.agent_publishers[source];
    } else if (const auto id = bridge::channelId(channel)) {
      pub = &out.agent_publishers[*id];
    }
    if (!pub) {
      ++(decoded ? out.other_messages : out.unattributed);
      return;
    }
    ++pub->logged;
    ++pub->per_kind[kind];
  };
  const logio::LogPass pass = timeline.read(path);
  if (!pass.open_error.empty()) throw std::runtime_error(pass.open_error);
  out.damage = pass.damage;

  // Sequences by the timeline's one rule, each stream to its publisher.
  for (const auto& [key, stream] : timeline.sequences()) {
    const std::string kind = bridge::channelKind(stream.channel);
    PublisherLog* pub = nullptr;
    if (simChannelKind(kind)) pub = &out.sim;
    else if (kind == "AFFINE") pub = stream.source_id > 0 ? &out.agent_publishers[stream.source_id] : nullptr;
    else if (const auto id = bridge::channelId(stream.channel)) pub = &out.agent_publishers[*id];
    if (!pub) continue;
    const SequenceCounts& c = stream.tracker.counts();
    pub->seq_gaps += c.lost;
    pub->seq_late += c.late;
    pub->seq_duplicate += c.duplicate;
  }
  return out;
}

}  // namespace swarm::timing
