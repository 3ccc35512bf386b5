#include "timing_run.hpp"

#include <sys/mman.h>

#include <cmath>
#include <fstream>
#include <memory>

#include "lcm_round_trip.hpp"
#include "loop_baseline.hpp"
#include "bridge/load_scenario.hpp"
#include "scenario/scenario.hpp"

namespace swarm::timing {
namespace {

LoopFigures loopFigures(const LoopBaseline& b, int64_t from, int64_t to, double period_us) {
  LoopFigures f;
  f.in_effect = b.inEffect();
  const Histogram late = histogramIn(b.lateness(), from, to);
  f.lateness_us = percentilesOf(late);
  f.period_us = percentilesOf(histogramIn(b.period(), from, to));
  f.period_p99_error_us = std::fabs(f.period_us.p99 - period_us);
  for (const Sample& s : b.lateness())
    if (s.wall_us >= from && s.wall_us <= to && s.value > period_us) ++f.misses;
  return f;
}

// Real-time arguments for the processes: the simulator above the agents, so
// its 1 kHz physics is never preempted by them.
void realtimeArgs(const TimingOptions& o, LaunchOptions& l) {
  if (o.fifo || o.sim_fifo) l.sim_args.insert(l.sim_args.end(), {"--fifo", "--fifo-priority=50"});
  if (o.fifo) l.agent_args.insert(l.agent_args.end(), {"--fifo", "--fifo-priority=40"});
  if (o.mlock) {
    l.sim_args.push_back("--mlock");
    l.agent_args.push_back("--mlock");
  }
  if (o.pin) {
    const int cpus = onlineCpus();
    l.sim_args.push_back("--cpu=" + std::to_string(cpus - 1));
    // One CPU for the simulator, the agents on CPU 0 (the processes take a
    // single CPU each; with two CPUs that is the other one).
    l.agent_args.push_back("--cpu=0");
  }
}

}  // namespace

// Every figure comes from the statuses in the log, so a log without the
// simulator's and every agent's final status, or one that misses published
// messages, would give zeros or a partial picture as if measured.
std::string notMeasuredReason(const TimingResult& r) {
  const std::string see = " (swarm-launch exit " + std::to_string(r.launch.exit_code) + ", see " +
                          r.launch.launcher_output + ")";
  if (!r.sim.seen) return "the log holds no simulator status" + see;
  if (r.fleet.agents == 0 || r.fleet.ticks == 0) return "the log holds no agent's timing status" + see;
  if (r.channel_audit.is_object() && !r.channel_audit.value("complete", false))
    return "the log is incomplete: " + std::to_string(r.channel_audit.value("missing", int64_t{0})) + " of " +
           std::to_string(r.channel_audit.value("published", int64_t{0})) + " published messages missing" +
           (r.channel_audit.value("recorder_still_writing", false) ? ", the recorder was still writing" : "") +
           " (per channel: " + r.opt.run_dir + "/log_audit.json)" + see;
  if (!r.channel_audit.is_object())
    return "no log audit (" + r.opt.run_dir + "/log_audit.json): completeness unknown" + see;
  if (r.audit.inexact_publishers > 0)
    return std::to_string(r.audit.inexact_publishers) + " processes left no final status in the log" + see;
  return "";
}

TimingResult runTiming(const TimingOptions& opt) {
  TimingResult r;
  r.opt = opt;
  scenario::LoadOptions lo;
  lo.agents = opt.agents;
  lo.mode = opt.mode;
  lo.duration_s = opt.duration_s;
  const scenario::ScenarioSpec spec = bridge::loadScenario(opt.scenario, lo);
  r.scenario_name = spec.name;
  r.lcm_url = spec.lcm_url;
  r.agent_ids = spec.allIds();
  r.physical = static_cast<int>(spec.physicalIds().size());
  r.period_us = spec.timing.dt_control_s * 1e6;

  LaunchOptions l;
  l.bin_dir = opt.bin_dir;
  l.scenario = opt.scenario;
  l.agents = opt.agents;
  l.mode = opt.mode;
  l.duration_s = opt.duration_s;
  l.out_dir = opt.run_dir;
  l.report = opt.report;
  realtimeArgs(opt, l);

  std::unique_ptr<LoopBaseline> other, fifo;
  std::unique_ptr<LcmRoundTrip> rtt;
  bool locked = false;
  if (opt.baselines) {
    LoopBaselineOptions bo;
    bo.period_ns = static_cast<int64_t>(std::llround(spec.timing.dt_control_s * 1e9));
    other = std::make_unique<LoopBaseline>(bo);
    // mlockall is per process: it covers this tool's threads, never the run's
    // processes (locks are not inherited across fork).
    locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
    bo.fifo = true;
    bo.fifo_priority = 45;
    bo.phase_ns = bo.period_ns / 2;  // half a period away from the other loop
    fifo = std::make_unique<LoopBaseline>(bo);
    rtt = std::make_unique<LcmRoundTrip>(spec.lcm_url, opt.fifo, 45);
  }
  const double timeout_s = spec.timing.start_timeout_s + 180 + opt.duration_s * (opt.mode == "realtime" ? 2 : 4);
  r.launch = runLaunch(l, timeout_s);
  if (other) other->stop();
  if (fifo) fifo->stop();
  if (rtt) rtt->stop();
  if (locked) munlockall();

  const std::string log_path = opt.run_dir + "/swarm.lcmlog";
  try {
    r.log = readRunLog(log_path);
  } catch (const std::exception& e) {
    r.error = std::string("no log: ") + e.what() + " (swarm-launch exit " + std::to_string(r.launch.exit_code) +
              ", see " + r.launch.launcher_output + ")";
    return r;
  }
  if (r.log.running_ticks == 0) {
    r.error = "the log holds no running tick (swarm-launch exit " + std::to_string(r.launch.exit_code) + ", see " +
              r.launch.launcher_output + ")";
    return r;
  }
  r.from_wall_us = r.log.first_tick_wall_us + static_cast<int64_t>(opt.warmup_s * 1e6);
  r.to_wall_us = r.log.last_tick_wall_us;
  if (r.to_wall_us <= r.from_wall_us) r.from_wall_us = r.log.first_tick_wall_us;

  r.agents = agentFigures(r.log, r.launch, r.from_wall_us, r.to_wall_us);
  r.fleet = fleetFigures(r.agents, r.period_us);
  if (r.log.sim_last) {
    r.sim.seen = true;
    r.sim.last = *r.log.sim_last;
  }
  if (auto it = r.launch.processes.find("sim"); it != r.launch.processes.end()) {
    r.sim.use = useIn(it->second, r.from_wall_us, r.to_wall_us);
    r.sim.scheduling = schedulingText(it->second.detail);
    r.sim.cpus = it->second.detail.cpus;
    r.sim.mlocked = it->second.detail.vm_lck_kb > 0;
  }
  if (auto it = r.launch.processes.find("logger"); it != r.launch.processes.end())
    r.logger = useIn(it->second, r.from_wall_us, r.to_wall_us);
  if (other) r.loop_other = loopFigures(*other, r.from_wall_us, r.to_wall_us, r.period_us);
  if (fifo) {
    r.loop_fifo = loopFigures(*fifo, r.from_wall_us, r.to_wall_us, r.period_us);
    r.loop_fifo->in_effect += locked ? ", mlockall" : ", mlockall refused";
  }
  if (rtt) {
    RoundTripFigures f;
    f.in_effect = rtt->inEffect();
    f.rtt_us = percentilesOf(histogramIn(rtt->roundTrip(), r.from_wall_us, r.to_wall_us));
    f.sent = rtt->sent();
    f.answered = rtt->answered();
    r.round_trip = f;
  }
  r.audit = auditLog(r.log, r.agent_ids, r.launch.udp_after - r.launch.udp_before);
  std::ifstream metrics(opt.run_dir + "/metrics.json");
  if (metrics) {
    try {
      metrics >> r.metrics;
    } catch (const std::exception&) {
      r.metrics = nullptr;
    }
  }
  std::ifstream audit(opt.run_dir + "/log_audit.json");
  if (audit) {
    try {
      audit >> r.channel_audit;
    } catch (const std::exception&) {
      r.channel_audit = nullptr;
    }
  }
  r.error = notMeasuredReason(r);
  return r;
}

}  // namespace swarm::timing
