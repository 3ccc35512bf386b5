// swarm-bench-summary: tools/swarm-bench's one table, from the JSON the
// benchmarks wrote in the same run:
//   swarm-bench-summary --formation F --dynamics F --world F --render F
//                       --timing F --lockstep F --sweep F     (each optional)
// One line per figure: what, value, the same-run baseline or raw reference
// beside it and their ratio, and the benchmark it came from. A missing or
// unreadable file is reported on its line, never guessed.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

using nlohmann::json;

json load(const std::string& path, const char* what) {
  if (path.empty()) return nullptr;
  std::ifstream in(path);
  json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    std::printf("%-46s (no figures: %s did not write valid JSON to %s)\n", what, what, path.c_str());
    return nullptr;
  }
  return j;
}

double num(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
}

void row(const std::string& what, const std::string& value, const std::string& beside, const std::string& source) {
  std::printf("%-46s %-22s %-34s %s\n", what.c_str(), value.c_str(), beside.c_str(), source.c_str());
}

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}
std::string fmt2(const char* f, double a, double b2) {
  char b[96];
  std::snprintf(b, sizeof b, f, a, b2);
  return b;
}

void formation(const json& j) {
  for (const json& t : j.value("control_step", json::array()))
    row("control step: " + t.value("name", std::string("?")), fmt("%.2f us", num(t, "median_us")),
        fmt("p90 %.2f us", num(t, "p90_us")), "swarm-bench-formation");
}

void dynamics(const json& j) {
  for (const json& r : j.value("results", json::array())) {
    const double ns = num(r, "cpu_ns_per_drone_step");
    row("dynamics step (RK4 + inner loop), " + std::to_string(r.value("drones", 0)) + " drones",
        fmt("%.0f ns/drone-step", ns), fmt("1 kHz x 100 drones: %.1f%% of a core", ns * 1e-9 * 1000 * 100 * 100),
        "swarm-bench-dynamics");
  }
}

void world(const json& j) {
  for (const json& r : j.value("rays", json::array()))
    row("sensor rays/s at " + fmt("%.2f m", num(r, "resolution_m")), fmt("%.2f M/s", num(r, "sensor_rays_per_s") * 1e-6),
        fmt2("raw castRay %.2f M/s (x%.1f)", num(r, "raw_castray_rays_per_s") * 1e-6, num(r, "sensor_over_raw_castray")),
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
    row("swarm-timing", "run failed", j["error"].get<std::string>(), "swarm-timing");
    return;
  }
  const json& f = j["fleet"];
  const json& b = j["baselines"];
  const json& r = j["ratios"];
  const std::string n = std::to_string(j.value("agents", 0)) + " agents";
  row("timing " + n + ": loop rate (mean, slowest)", fmt2("%.3f / %.3f Hz", num(f, "loop_rate_hz"), num(f, "loop_rate_min_hz")),
      "", "swarm-timing");
  const json bare = b.value("sleep_loop_sched_other", json::object());
  const json bl = bare.value("lateness_us", json::object());
  row("timing " + n + ": wake-up lateness p50 (median agent)", fmt("%.0f us", num(f["lateness_p50_us"], "median")),
      fmt2("bare loop %.0f us (x%.2f)", num(bl, "p50"), num(r, "lateness_p50")), "swarm-timing");
  row("timing " + n + ": wake-up lateness p99 (median agent)", fmt("%.0f us", num(f["lateness_p99_us"], "median")),
      fmt2("bare loop %.0f us (x%.2f)", num(bl, "p99"), num(r, "lateness_p99")), "swarm-timing");
  row("timing " + n + ": wake-up lateness max", fmt("%.0f us", num(f, "lateness_max_us")),
      fmt2("bare loop %.0f us (x%.2f)", num(bl, "max"), num(r, "lateness_max")), "swarm-timing");
  row("timing " + n + ": deadline misses", fmt("%.3f %% of ticks", 100 * num(f, "miss_rate")), "", "swarm-timing");
  const json& e = j["end_to_end_us"];
  const json rt = b.value("lcm_round_trip", json::object()).value("rtt_us", json::object());
  row("timing " + n + ": state -> command p50", fmt("%.0f us", num(e, "p50")),
      fmt2("LCM round trip %.0f us (x%.2f)", num(rt, "p50"), num(r, "end_to_end_p50_over_round_trip_p50")),
      "swarm-timing");
  row("timing " + n + ": state -> command p99", fmt("%.0f us", num(e, "p99")),
      fmt2("LCM round trip %.0f us (x%.2f)", num(rt, "p99"), num(r, "end_to_end_p99_over_round_trip_p99")),
      "swarm-timing");
  const json& a = j["messages"]["audit"];
  row("timing " + n + ": messages missing from the log", fmt2("%.0f of %.0f", num(a, "missing"), num(a, "reported")),
      fmt("kernel rcvbuf drops %.0f", num(a["kernel_udp"], "rcvbuf_errors")), "swarm-timing");
}

// The paper's 7 agents in lockstep (tools/swarm-bench writes this file:
// simulated_s, wall_s of the whole swarm-launch command, the run's metrics).
void lockstep(const json& j) {
  const std::string what = "lockstep, paper's 7 agents, full log";
  if (j.contains("error")) {
    row(what, "run failed", j["error"].get<std::string>(), "swarm-launch");
    return;
  }
  const json m = load(j.value("metrics", std::string()), "swarm-report");
  const double rtf = m.is_null() ? 0.0 : m.value("sim_status", json::object()).value("realtime_factor", 0.0);
  const double wall = num(j, "wall_s"), sim = num(j, "simulated_s");
  row(what, fmt("%.1f sim s / wall s", rtf), "peer gym-pybullet-drones: 2.3", "swarm-launch");
  row("  the whole command (start-up, log, report)", fmt2("%.0f s in %.1f s", sim, wall),
      fmt("%.1f sim s / wall s", wall > 0 ? sim / wall : 0.0), "swarm-launch");
  if (!m.is_null())
    row("  messages dropped (log against publishers)", fmt("%.0f", num(m, "messages_dropped")), "", "swarm-report");
}

void sweep(const json& j) {
  for (const json& p : j.value("points", json::array())) {
    const std::string n = "scale N=" + std::to_string(p.value("agents", 0));
    if (!p.value("error", json(nullptr)).is_null()) {
      row(n, "run failed", p["error"].get<std::string>(), "swarm-bench-system");
      continue;
    }
    row(n + ": real-time factor, deadline misses",
        fmt2("%.3f, %.3f %%", num(p, "realtime_factor"), 100 * num(p, "miss_rate")),
        fmt2("late p99 %.0f us, bare loop %.0f us", num(p, "lateness_p99_median_us"), num(p, "bare_loop_lateness_p99_us")),
        "swarm-bench-system");
    row(n + ": per agent rx msg/s, wake-ups/s",
        fmt2("%.0f, %.0f", num(p["receive_rate_per_agent_hz"], "median"), num(p["wakeups_per_agent_hz"], "median")),
        fmt2("max %.0f, %.0f", num(p["receive_rate_per_agent_hz"], "max"), num(p["wakeups_per_agent_hz"], "max")),
        "swarm-bench-system");
    row(n + ": per agent CPU, VmRSS (Pss)",
        fmt2("%.1f %%, %.1f MB", 100 * num(p["cpu_per_agent_cores"], "median"), num(p["vm_rss_per_agent_mb"], "median")),
        fmt2("Pss %.1f MB, private %.1f MB", num(p, "pss_per_agent_mb"), num(p, "rss_anon_per_agent_mb")),
        "swarm-bench-system");
    row(n + ": simulator tick mean / p99",
        fmt2("%.0f / %.0f us", num(p["sim_tick_cost_us"], "mean"), num(p["sim_tick_cost_us"], "p99")),
        fmt2("sim CPU %.0f %%, %.1f MB", 100 * num(p, "sim_cpu_cores"), num(p, "sim_vm_rss_mb")), "swarm-bench-system");
    const json ls = p.value("lockstep_sim_s_per_wall_s", json(nullptr));
    row(n + ": lockstep", ls.is_number() ? fmt("%.2f sim s / wall s", ls.get<double>()) : "failed",
        fmt("all processes %.2f cores (real time)", num(p, "total_cpu_cores")), "swarm-bench-system");
  }
}

int doMain(int argc, char** argv) {
  std::string f_formation, f_dynamics, f_world, f_render, f_timing, f_lockstep, f_sweep;
  CLI::App app{"swarm-bench-summary: one table from the benchmarks' JSON"};
  app.add_option("--formation", f_formation);
  app.add_option("--dynamics", f_dynamics);
  app.add_option("--world", f_world);
  app.add_option("--render", f_render);
  app.add_option("--timing", f_timing);
  app.add_option("--lockstep", f_lockstep);
  app.add_option("--sweep", f_sweep);
  CLI11_PARSE(app, argc, argv);
  row("figure", "value", "beside it (same run)", "benchmark");
  row(std::string(46, '-'), std::string(22, '-'), std::string(34, '-'), "---------");
  if (json j = load(f_formation, "swarm-bench-formation"); !j.is_null()) formation(j);
  if (json j = load(f_dynamics, "swarm-bench-dynamics"); !j.is_null()) dynamics(j);
  if (json j = load(f_world, "swarm-bench-world"); !j.is_null()) world(j);
  if (json j = load(f_render, "swarm-bench-render"); !j.is_null()) render(j);
  if (json j = load(f_timing, "swarm-timing"); !j.is_null()) timing(j);
  if (json j = load(f_lockstep, "swarm-launch (lockstep)"); !j.is_null()) lockstep(j);
  if (json j = load(f_sweep, "swarm-bench-system"); !j.is_null()) sweep(j);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return doMain(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "swarm-bench-summary: " << e.what() << "\n";
    return 2;
  }
}
