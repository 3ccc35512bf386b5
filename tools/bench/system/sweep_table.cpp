#include "sweep_table.hpp"

#include <cstdio>

namespace swarm::bench {

void printSweepTable(const std::vector<SweepPoint>& points, std::ostream& out) {
  char line[512];
  // Per agent: receive rate (messages accepted per second) and wake-ups
  // (voluntary context switches per second, every thread) as median / max
  // over agents: if the transport delivered every agent's traffic to every
  // process, both would grow with N.
  std::snprintf(line, sizeof line, "%5s %5s %6s %8s %8s %9s %9s %13s %13s %7s %7s %7s %6s %8s %7s %7s %6s %9s\n", "N",
                "phys", "RTF", "miss%", "late99", "bare99", "e2e p99", "rx/s agent", "wake/s agent", "cpu%ag",
                "rss MB", "pss MB", "anon", "tick us", "sim%", "simMB", "cores", "lockstep");
  out << line;
  std::snprintf(line, sizeof line, "%5s %5s %6s %8s %8s %9s %9s %13s %13s %7s %7s %7s %6s %8s %7s %7s %6s %9s\n", "", "",
                "", "", "[us]", "[us]", "[us]", "med/max", "med/max", "median", "median", "median", "MB", "mean/p99",
                "", "", "total", "sim s/s");
  out << line;
  for (const SweepPoint& p : points) {
    if (!p.error.empty()) {
      std::snprintf(line, sizeof line, "%5d  real-time run failed: %s\n", p.agents, p.error.c_str());
      out << line;
      continue;
    }
    char rx[32], wake[32], tick[32], ls[32];
    std::snprintf(rx, sizeof rx, "%.0f/%.0f", p.rx_median_hz, p.rx_max_hz);
    std::snprintf(wake, sizeof wake, "%.0f/%.0f", p.wakeups_median_hz, p.wakeups_max_hz);
    std::snprintf(tick, sizeof tick, "%.0f/%.0f", p.sim_tick_mean_us, p.sim_tick_p99_us);
    if (p.lockstep_factor)
      std::snprintf(ls, sizeof ls, "%.2f", *p.lockstep_factor);
    else
      std::snprintf(ls, sizeof ls, "%s", p.lockstep_error.empty() ? "-" : "failed");
    std::snprintf(line, sizeof line,
                  "%5d %5d %6.3f %8.3f %8.0f %9.0f %9.0f %13s %13s %7.1f %7.1f %7.1f %6.1f %8s %7.0f %7.1f %6.2f %9s\n",
                  p.agents, p.physical, p.realtime_factor, 100 * p.miss_rate, p.lateness_p99_median_us,
                  p.bare_lateness_p99_us, p.e2e_p99_us, rx, wake, 100 * p.cpu_median, p.rss_median_mb, p.pss_median_mb,
                  p.anon_median_mb, tick, 100 * p.sim_cpu, p.sim_rss_mb, p.total_cpu, ls);
    out << line;
  }
  // Every measured drop, per point: what the kernel, LCM and the log lost.
  std::snprintf(line, sizeof line, "\n%5s %10s %10s %9s %10s %9s %8s %8s %8s %9s\n", "N", "deadlines", "skipped",
                "rate min", "published", "missing", "pub fail", "kernel", "holes", "late/dup");
  out << line;
  for (const SweepPoint& p : points) {
    if (!p.error.empty()) continue;
    char ld[32];
    std::snprintf(ld, sizeof ld, "%lld/%lld", static_cast<long long>(p.seq_late), static_cast<long long>(p.seq_duplicate));
    std::snprintf(line, sizeof line, "%5d %10lld %10lld %9.2f %10lld %9lld %8lld %8lld %8lld %9s\n", p.agents,
                  static_cast<long long>(p.deadlines), static_cast<long long>(p.deadlines_skipped), p.tick_rate_min_hz,
                  static_cast<long long>(p.msgs_reported), static_cast<long long>(p.msgs_missing),
                  static_cast<long long>(p.publish_failed), static_cast<long long>(p.kernel_drops),
                  static_cast<long long>(p.seq_holes), ld);
    out << line;
  }
  out << "  RTF: simulated s / wall s in real time; miss%: deadlines passed without their tick's output (late ticks\n"
         "  and periods skipped after an overrun) over all deadlines; rate min: the slowest agent's achieved tick rate [Hz];\n"
         "  published/missing: messages the processes reported / not in the log; pub fail: publishes LCM refused;\n"
         "  kernel: UDP receive-buffer drops; holes/late/dup: sequence numbers never logged / logged late / twice;\n"
         "  late99: median over agents of the p99 wake-up lateness; bare99: a bare clock_nanosleep loop's, same run;\n"
         "  e2e: state published -> command received (simulator); rx/s: messages accepted per agent per second;\n"
         "  wake/s: voluntary context switches per agent process per second; rss: VmRSS (shared libraries included),\n"
         "  pss: shared pages split among the processes, anon: private memory; tick: simulator tick cost;\n"
         "  lockstep: simulated s per wall s with the simulator waiting for every command.\n";
  for (const SweepPoint& p : points)
    if (!p.lockstep_error.empty()) out << "  lockstep N=" << p.agents << ": " << p.lockstep_error << "\n";
}

}  // namespace swarm::bench
