// swarm-tune: flies a scenario in one process (no middleware, no real time)
// and prints the formation error, distances and collisions over time. For
// tuning gains quickly; the real runs go through swarm-launch.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>

#include "autonomy/in_process_swarm.hpp"

int main(int argc, char** argv) {
  std::string path;
  double every_s = 1.0;
  std::optional<double> duration;
  std::optional<uint64_t> seed;
  std::optional<int> agents;
  bool positions = false;
  double settle_s = -1;
  int stop_id = 0;
  double stop_at_s = -1;
  CLI::App app{"swarm-tune: fly a scenario in one process and print its formation error over time."};
  app.add_option("scenario", path)->required();
  app.add_option("--every", every_s, "print period [s]");
  app.add_option("--duration", duration, "simulated seconds");
  app.add_option("--agents", agents, "number of agents (scale scenarios)");
  app.add_option("--seed", seed, "instead of the scenario's seed (start jitter, sensor noise, wind)");
  app.add_flag("--positions", positions, "also print every agent's position and target error");
  app.add_option("--settle", settle_s, "also report the mean and max formation error after this time [s]");
  app.add_option("--stop-agent", stop_id, "stop this agent (as a killed process: its drone goes failsafe)");
  app.add_option("--stop-at", stop_at_s, "... at this time [s]");
  CLI11_PARSE(app, argc, argv);
  try {
    swarm::scenario::LoadOptions lo;
    lo.duration_s = duration;
    lo.agents = agents;
    lo.seed = seed;
    const auto spec = swarm::scenario::loadScenario(path, lo);
    swarm::autonomy::InProcessSwarm swarm(spec);
    const int64_t ticks = static_cast<int64_t>(spec.duration_s / spec.timing.dt_control_s);
    const int64_t print_every = std::max<int64_t>(1, static_cast<int64_t>(every_s / spec.timing.dt_control_s));
    double max_err = 0, min_d = 1e9, min_c = 1e9, settled_sum = 0, settled_max = 0;
    int64_t settled_n = 0;
    int collisions = 0;
    int64_t reconfiguring_ticks = 0;
    double min_span = 1e9;
    for (int64_t k = 0; k < ticks; ++k) {
      if (stop_id > 0 && stop_at_s >= 0 && k == static_cast<int64_t>(stop_at_s / spec.timing.dt_control_s))
        swarm.stopAgent(stop_id);
      const auto s = swarm.step();
      if (s.t_s > spec.mission.takeoff_s) max_err = std::max(max_err, s.formation_error_m);
      if (settle_s >= 0 && s.t_s >= settle_s) {
        settled_sum += s.formation_error_m;
        settled_max = std::max(settled_max, s.formation_error_m);
        ++settled_n;
      }
      min_d = std::min(min_d, s.min_interdrone_m);
      min_c = std::min(min_c, s.min_clearance_m);
      collisions += s.collisions;
      reconfiguring_ticks += s.any_reconfiguring;
      if (s.t_s > spec.mission.takeoff_s && s.wing_span_m > 0) min_span = std::min(min_span, s.wing_span_m);
      if (k % print_every == 0)
        std::printf("t=%6.2f err=%6.3f min_dist=%5.2f min_clear=%5.2f span=%5.2f %s%s%s\n", s.t_s, s.formation_error_m,
                    s.min_interdrone_m, s.min_clearance_m, s.wing_span_m, s.any_avoiding ? "avoiding" : "",
                    s.any_reconfiguring ? " reconfiguring" : "", s.collisions ? " COLLISION" : "");
      if (positions && k % print_every == 0) {
        for (int id : spec.allIds()) {
          const Eigen::Vector3d p = swarm.position(id), e = p - swarm.target(id);
          const auto& o = swarm.outputs(id);
          std::printf("    %d %-8s p=(%6.2f %6.2f %5.2f) e=(%5.2f %5.2f) v_cmd=(%5.2f %5.2f) a_des=(%5.2f %5.2f %5.2f)%s\n", id,
                      swarm::scenario::toString(spec.roleOf(id)), p.x(), p.y(), p.z(), e.x(), e.y(), o.v_des_W.x(),
                      o.v_des_W.y(), o.a_des_W.x(), o.a_des_W.y(), o.a_des_W.z(), o.avoiding ? " avoiding" : "");
        }
      }
    }
    if (settle_s >= 0 && settled_n > 0)
      std::printf("after %.1f s: mean_err=%.3f max_err=%.3f\n", settle_s, settled_sum / settled_n, settled_max);
    std::printf("max_err_after_takeoff=%.3f min_dist=%.2f min_clear=%.2f collisions=%d reconfiguring_ticks=%lld min_span=%.2f\n",
                max_err, min_d, min_c, collisions, static_cast<long long>(reconfiguring_ticks), min_span);
  } catch (const std::exception& e) {
    std::cerr << "swarm-tune: " << e.what() << "\n";
    return 2;
  }
}
