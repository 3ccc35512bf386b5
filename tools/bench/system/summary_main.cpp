// swarm-bench-summary: tools/swarm-bench's one table, from the JSON the
// benchmarks wrote in the same run:
//   swarm-bench-summary --formation F --dynamics F --world F --render F
//                       --timing F --lockstep F --sweep F --peer F  (each optional)
// One line per figure: what, value, the same-run baseline or raw reference
// beside it and their ratio, and the benchmark it came from. A missing or
// unreadable file is reported on its line, never guessed; a figure a file
// does not hold prints "not measured" (never a zero), and the exit status is
// then 1. A peer simulator is printed only when measured in the same run
// (--peer, the JSON of the optional peer benchmark); otherwise "not measured".
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "guarded_main.hpp"

namespace {

using nlohmann::json;

int g_not_measured = 0;  // figures a run should have given and did not
// Our lockstep real-time factor per drone count, as printed above (the
// paper's 7 agents, each sweep point), for the rows beside the peer.
std::map<int, double> g_ours_lockstep;

json load(const std::string& path, const char* what) {
  if (path.empty()) return nullptr;
  std::ifstream in(path);
  json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    std::printf("%-56s (not measured: %s did not write valid JSON to %s)\n", what, what, path.c_str());
    ++g_not_measured;
    return nullptr;
  }
  return j;
}

// A figure, or nothing when the file does not hold it (null, missing, not a number).
std::optional<double> num(const json& j, const char* key) {
  if (!j.is_object()) return std::nullopt;
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}
std::optional<double> scaled(std::optional<double> v, double k) { return v ? std::optional(*v * k) : v; }
const json& sub(const json& j, const char* key) {
  static const json none;
  return j.is_object() && j.contains(key) ? j[key] : none;
}

void row(const std::string& what, const std::string& value, const std::string& beside, const std::string& source) {
  std::printf("%-56s %-22s %-34s %s\n", what.c_str(), value.c_str(), beside.c_str(), source.c_str());
}

// Formatted figures; "not measured" (and counted) when one is missing.
std::string fmt(const char* f, std::optional<double> a) {
  if (!a) {
    ++g_not_measured;
    return "not measured";
  }
  char b[96];
  std::snprintf(b, sizeof b, f, *a);
  return b;
}
std::string fmt2(const char* f, std::optional<double> a, std::optional<double> b2) {
  if (!a || !b2) {
    ++g_not_measured;
    return "not measured";
  }
  char b[128];
  std::snprintf(b, sizeof b, f, *a, *b2);
  return b;
}
std::string fmt3(const char* f, std::optional<double> a, std::optional<double> b2, std::optional<double> c) {
  if (!a || !b2 || !c) {
    ++g_not_measured;
    return "not measured";
  }
  char b[128];
  std::snprintf(b, sizeof b, f, *a, *b2, *c);
  return b;
}

void formation(const json& j) {
  for (const json& t : j.value("control_step", json::array()))
    row("control step: " + t.value("name", std::string("?")), fmt("%.2f us", num(t, "median_us")),
        fmt("p90 %.2f us", num(t, "p90_us")), "swarm-bench-formation");
}

void dynamics(const json& j) {
  for (const json& r : j.value("results", json::array())) {
    const std::optional<double> ns = num(r, "cpu_ns_per_drone_step");
    row("dynamics step (RK4 + inner loop), " + std::to_string(r.value("drones", 0)) + " drones",
        fmt("%.0f ns/drone-step", ns), fmt("1 kHz x 100 drones: %.1f%% of a core", scaled(ns, 1e-9 * 1000 * 100 * 100)),
        "swarm-bench-dynamics");
  }
}

void world(const json& j) {
  for (const json& r : j.value("rays", json::array()))
    row("sensor rays/s at " + fmt("%.2f m", num(r, "resolution_m")), fmt("%.2f M/s", scaled(num(r, "sensor_rays_per_s"), 1e-6)),
        fmt2("raw castRay %.2f M/s (x%.1f)", scaled(num(r, "raw_castray_rays_per_s"), 1e-6), num(r, "sensor_over_raw_castray")),
        "swarm-bench-world");
  for (const json& t : j.value("sensing_tick", json::array()))
    row("sensing tick: " + std::to_string(t.value("drones", 0)) + " drones x " + std::to_string(t.value("beams", 0)) +
            " beams",
        fmt("%.3f ms", num(t, "sensor_ms")), fmt("castRay %.3f ms", num(t, "castray_ms")), "swarm-bench-world");
  for (const json& c : j.value("collision_step", json::array()))
    row("collision step, " + std::to_string(c.value("drones", 0)) + " drones", fmt("%.1f us", num(c, "step_us")),
        fmt("raw FCL vs octree %.1f us", num(c, "raw_fcl_obstacles_us")), "swarm-bench-world");
}

void render(const json& j) {
  for (const json& f : j.value("fps", json::array()))
    row("render " + f.value("world", std::string("?")) + " " + f.value("view", std::string("?")) + " " +
            std::to_string(f.value("width", 0)) + "x" + std::to_string(f.value("height", 0)),
        fmt("%.0f fps", num(f, "fps")), std::to_string(f.value("voxels", 0)) + " voxels", "swarm-bench-render");
}

void timing(const json& j) {
  if (!j.value("error", json(nullptr)).is_null()) {
    row("swarm-timing", "not measured", j["error"].get<std::string>(), "swarm-timing");
    ++g_not_measured;
    return;
  }
  const json& f = sub(j, "fleet");
  const json& b = sub(j, "baselines");
  const json& r = sub(j, "ratios");
  const std::string n = std::to_string(j.value("agents", 0)) + " agents";
  row("timing " + n + ": loop rate (mean, slowest)", fmt2("%.3f / %.3f Hz", num(f, "loop_rate_hz"), num(f, "loop_rate_min_hz")),
      "", "swarm-timing");
  row("timing " + n + ": achieved tick rate (median, min)",
      fmt2("%.3f / %.3f Hz", num(sub(f, "tick_rate_hz"), "median"), num(f, "tick_rate_min_hz")), "", "swarm-timing");
  const json& bl = sub(sub(b, "sleep_loop_sched_other"), "lateness_us");
  row("timing " + n + ": wake-up lateness p50 (median agent)", fmt("%.0f us", num(sub(f, "lateness_p50_us"), "median")),
      fmt2("bare loop %.0f us (x%.2f)", num(bl, "p50"), num(r, "lateness_p50")), "swarm-timing");
  row("timing " + n + ": wake-up lateness p99 (median agent)", fmt("%.0f us", num(sub(f, "lateness_p99_us"), "median")),
      fmt2("bare loop %.0f us (x%.2f)", num(bl, "p99"), num(r, "lateness_p99")), "swarm-timing");
  row("timing " + n + ": wake-up lateness max", fmt("%.0f us", num(f, "lateness_max_us")),
      fmt2("bare loop %.0f us (x%.2f)", num(bl, "max"), num(r, "lateness_max")), "swarm-timing");
  // A file from before strict counting has no "deadlines": its miss rate
  // left out skipped periods and is not shown as strict.
  const std::optional<double> rate = num(f, "deadlines") ? num(f, "miss_rate") : std::nullopt;
  row("timing " + n + ": deadline misses (strict)", fmt("%.3f %% of deadlines", scaled(rate, 100)),
      fmt3("%.0f of %.0f, %.0f periods skipped", num(f, "deadline_misses"), num(f, "deadlines"),
           num(f, "deadlines_skipped")),
      "swarm-timing");
  const json& e = sub(j, "end_to_end_us");
  const json& rt = sub(sub(b, "lcm_round_trip"), "rtt_us");
  row("timing " + n + ": state -> command p50", fmt("%.0f us", num(e, "p50")),
      fmt2("LCM round trip %.0f us (x%.2f)", num(rt, "p50"), num(r, "end_to_end_p50_over_round_trip_p50")),
      "swarm-timing");
  row("timing " + n + ": state -> command p99", fmt("%.0f us", num(e, "p99")),
      fmt2("LCM round trip %.0f us (x%.2f)", num(rt, "p99"), num(r, "end_to_end_p99_over_round_trip_p99")),
      "swarm-timing");
  const json& a = sub(sub(j, "messages"), "audit");
  row("timing " + n + ": messages missing from the log", fmt2("%.0f of %.0f", num(a, "missing"), num(a, "reported")),
      fmt2("kernel rcvbuf drops %.0f, publish failures %.0f", num(sub(a, "kernel_udp"), "rcvbuf_errors"),
           num(a, "publish_failed")),
      "swarm-timing");
  row("timing " + n + ": sequence holes / late / duplicate (log)",
      fmt3("%.0f / %.0f / %.0f", num(a, "seq_gaps"), num(a, "seq_late"), num(a, "seq_duplicate")),
      fmt3("agents saw %.0f / %.0f / %.0f", num(f, "msgs_lost"), num(f, "msgs_late"), num(f, "msgs_duplicate")),
      "swarm-timing");
}

// The peer simulator's figure for `drones`, measured in the same run by the
// optional peer benchmark (tools/bench/peer: {"peer", "version", "points":
// [{"drones", "realtime_factor" or "error"}]}, or {"error"} when it was not
// run or could not be installed); "not measured" with the reason otherwise,
// never a remembered number. Not counted as missing: the peer is optional.
std::string peerName(const json& peer) {
  return peer.value("peer", std::string("?")) + " " + peer.value("version", std::string("?"));
}
std::string peerBeside(const json& peer, int drones) {
  if (!peer.is_object()) return "peer: not measured (no peer benchmark in this run)";
  if (peer.contains("error")) return "peer: not measured (" + peer.value("error", std::string("?")) + ")";
  for (const json& p : peer.value("points", json::array())) {
    if (p.value("drones", 0) != drones) continue;
    if (!num(p, "realtime_factor")) return "peer: not measured (" + p.value("error", std::string("no figure")) + ")";
    char b[128];
    std::snprintf(b, sizeof b, "peer %s: %.2f", peerName(peer).c_str(), *num(p, "realtime_factor"));
    return b;
  }
  return "peer: not measured (not flown with " + std::to_string(drones) + " drones)";
}

// Both systems' real-time factors for each drone count either flew, side by
// side: ours in lockstep (full system: agent processes, LCM, range sensing,
// log) and the peer's (one process, no sensing; tools/bench/peer says what).
void sideBySide(const json& peer) {
  std::set<int> counts;
  for (const auto& [n, factor] : g_ours_lockstep) counts.insert(n);
  if (peer.is_object())
    for (const json& p : peer.value("points", json::array())) counts.insert(p.value("drones", 0));
  std::string how = "peer: not measured";
  if (peer.is_object() && !peer.contains("error"))
    how = "peer " + peerName(peer) + " (" + peer.value("engine", std::string("?")) + ", physics " +
          std::to_string(peer.value("physics_hz", 0)) + " Hz, control " + std::to_string(peer.value("control_hz", 0)) +
          " Hz, no sensing)";
  std::printf("\nreal-time factor (simulated s / wall s), both systems in this run; %s\n", how.c_str());
  for (const int n : counts) {
    const auto ours = g_ours_lockstep.find(n);
    char b[64] = "ours: not flown";
    if (ours != g_ours_lockstep.end()) std::snprintf(b, sizeof b, "ours %.2f (lockstep)", ours->second);
    row("  " + std::to_string(n) + " drones", b, peerBeside(peer, n), "swarm-bench + tools/bench/peer");
  }
}

// The paper's 7 agents in lockstep (tools/swarm-bench writes this file:
// simulated_s, wall_s of the whole swarm-launch command, the run's metrics).
void lockstep(const json& j, const std::string& dir, const json& peer) {
  const std::string what = "lockstep, paper's 7 agents, full log";
  if (j.contains("error")) {
    row(what, "not measured", j["error"].get<std::string>(), "swarm-launch");
    ++g_not_measured;
    return;
  }
  // "metrics": the run's metrics.json, relative to the folder of this file.
  std::string metrics = j.value("metrics", std::string());
  if (!metrics.empty() && metrics[0] != '/') metrics = dir + "/" + metrics;
  const json m = load(metrics, "swarm-report");
  const std::optional<double> wall = num(j, "wall_s"), sim = num(j, "simulated_s");
  const std::optional<double> factor = num(sub(m, "sim_status"), "realtime_factor");
  if (factor) g_ours_lockstep.emplace(7, *factor);
  row(what, fmt("%.1f sim s / wall s", factor), peerBeside(peer, 7), "swarm-launch");
  row("  the whole command (start-up, log, report)", fmt2("%.0f s in %.1f s", sim, wall),
      fmt("%.1f sim s / wall s", sim && wall && *wall > 0 ? std::optional(*sim / *wall) : std::nullopt), "swarm-launch");
  row("  messages lost / late / duplicate",
      fmt3("%.0f / %.0f / %.0f", num(m, "messages_dropped"), num(m, "messages_late"), num(m, "messages_duplicate")),
      "(sequence numbers, swarm-report)", "swarm-report");
  const json& a = sub(m, "log_audit");
  row("  log against publishers: missing", fmt2("%.0f of %.0f", num(a, "missing"), num(a, "published")),
      fmt("publish failures %.0f; kernel drops: not counted by swarm-launch", num(a, "publish_failed")),
      "swarm-launch");
}

void sweep(const json& j, const json& peer) {
  for (const json& p : j.value("points", json::array())) {
    const int agents = p.value("agents", 0);
    const std::string n = "scale N=" + std::to_string(agents);
    if (!p.value("error", json(nullptr)).is_null()) {
      row(n, "not measured", p["error"].get<std::string>(), "swarm-bench-system");
      ++g_not_measured;
      continue;
    }
    const std::optional<double> rate = num(p, "deadlines") ? num(p, "miss_rate") : std::nullopt;
    row(n + ": real-time factor, deadline misses (strict)",
        fmt2("%.3f, %.3f %%", num(p, "realtime_factor"), scaled(rate, 100)),
        fmt2("late p99 %.0f us, bare loop %.0f us", num(p, "lateness_p99_median_us"), num(p, "bare_loop_lateness_p99_us")),
        "swarm-bench-system");
    row(n + ": deadlines, skipped, slowest tick rate",
        fmt3("%.0f, %.0f, %.2f Hz", num(p, "deadlines"), num(p, "deadlines_skipped"), num(p, "tick_rate_min_hz")), "",
        "swarm-bench-system");
    const json& msg = sub(p, "messages");
    row(n + ": messages missing from the log", fmt2("%.0f of %.0f", num(msg, "missing"), num(msg, "reported")),
        fmt2("kernel drops %.0f, publish failures %.0f", num(msg, "kernel_rcvbuf_drops"), num(msg, "publish_failed")),
        "swarm-bench-system");
    row(n + ": sequence holes / late / duplicate (log)",
        fmt3("%.0f / %.0f / %.0f", num(msg, "seq_holes"), num(msg, "seq_late"), num(msg, "seq_duplicate")), "",
        "swarm-bench-system");
    row(n + ": per agent rx msg/s, wake-ups/s",
        fmt2("%.0f, %.0f", num(sub(p, "receive_rate_per_agent_hz"), "median"), num(sub(p, "wakeups_per_agent_hz"), "median")),
        fmt2("max %.0f, %.0f", num(sub(p, "receive_rate_per_agent_hz"), "max"), num(sub(p, "wakeups_per_agent_hz"), "max")),
        "swarm-bench-system");
    const std::optional<double> cpu = num(sub(p, "cpu_per_agent_cores"), "median");
    row(n + ": per agent CPU, VmRSS (Pss)",
        fmt2("%.1f %%, %.1f MB", scaled(cpu, 100), num(sub(p, "vm_rss_per_agent_mb"), "median")),
        fmt2("Pss %.1f MB, private %.1f MB", num(p, "pss_per_agent_mb"), num(p, "rss_anon_per_agent_mb")),
        "swarm-bench-system");
    const std::optional<double> sim_cpu = num(p, "sim_cpu_cores");
    row(n + ": simulator tick mean / p99",
        fmt2("%.0f / %.0f us", num(sub(p, "sim_tick_cost_us"), "mean"), num(sub(p, "sim_tick_cost_us"), "p99")),
        fmt2("sim CPU %.0f %%, %.1f MB", scaled(sim_cpu, 100), num(p, "sim_vm_rss_mb")),
        "swarm-bench-system");
    const std::optional<double> factor = num(p, "lockstep_sim_s_per_wall_s");
    if (factor) g_ours_lockstep.emplace(agents, *factor);  // the paper's 7 agents first, when both flew 7
    row(n + ": lockstep", fmt("%.2f sim s / wall s", factor), peerBeside(peer, agents), "swarm-bench-system");
  }
}

int doMain(int argc, char** argv) {
  std::string f_formation, f_dynamics, f_world, f_render, f_timing, f_lockstep, f_sweep, f_peer;
  CLI::App app{"swarm-bench-summary: one table from the benchmarks' JSON"};
  app.add_option("--formation", f_formation);
  app.add_option("--dynamics", f_dynamics);
  app.add_option("--world", f_world);
  app.add_option("--render", f_render);
  app.add_option("--timing", f_timing);
  app.add_option("--lockstep", f_lockstep);
  app.add_option("--sweep", f_sweep);
  app.add_option("--peer", f_peer, "the optional peer benchmark's JSON of this run");
  CLI11_PARSE(app, argc, argv);
  row("figure", "value", "beside it (same run)", "benchmark");
  row(std::string(56, '-'), std::string(22, '-'), std::string(34, '-'), "---------");
  if (json j = load(f_formation, "swarm-bench-formation"); !j.is_null()) formation(j);
  if (json j = load(f_dynamics, "swarm-bench-dynamics"); !j.is_null()) dynamics(j);
  if (json j = load(f_world, "swarm-bench-world"); !j.is_null()) world(j);
  if (json j = load(f_render, "swarm-bench-render"); !j.is_null()) render(j);
  if (json j = load(f_timing, "swarm-timing"); !j.is_null()) timing(j);
  const json peer = load(f_peer, "peer benchmark");
  if (json j = load(f_lockstep, "swarm-launch (lockstep)"); !j.is_null())
    lockstep(j, std::filesystem::path(f_lockstep).parent_path().string(), peer);
  if (json j = load(f_sweep, "swarm-bench-system"); !j.is_null()) sweep(j, peer);
  sideBySide(peer);
  if (g_not_measured > 0) {
    std::printf("\n%d figures not measured (see the lines above): this table is incomplete\n", g_not_measured);
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return swarm::process::guardedMain("swarm-bench-summary", 2, doMain, argc, argv); }
