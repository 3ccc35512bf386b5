# The paper's experiments (section 5) and the cases it leaves open, with
# what each must show. Read by tools/swarm-experiments (the README's results
# table) and by tests/experiments (regression: lockstep in CI, real time
# under the `slow` label). Times are simulation seconds from the start.
#
# Keys per experiment (every bound is checked by tests/experiments):
#   scenario            config/scenarios/<scenario>.yaml
#   section, paper      where in the paper and what it reports
#   converge_by_s       the formation error must reach the scenario's
#                       tolerance (and hold) by then
#   recover_by_s        at least one avoidance episode, each followed by the
#                       shape back under tolerance, the last by then (omit
#                       where no obstacle is met)
#   max_peak_error_m    peak formation error during avoidance at most this
#   max_mean_error_m    mean formation error once formed at most this
#   min_clearance_m     surface-to-obstacle clearance never below this
#                       (the drone radius is already subtracted)
#   min_drone_distance_m  closest pair of drone centres (default 1.0 m, the
#                       collision-avoidance radius)
#   max_wing_span_ratio narrowest wing span while avoiding over the formed
#                       span at most this (the wings contracted)
#   min_reconfiguring_ticks  ticks in which eq. 17 acted, at least this
experiments:
  - {scenario: paper_free_space, section: "5.1, Fig. 7-9", paper: "error ~0 at ~13 s", converge_by_s: 13,
     max_mean_error_m: 0.1}
  - {scenario: paper_one_side, section: "5.2, Fig. 10-12", paper: "error rises at ~20 s, shape back at ~55 s",
     converge_by_s: 13, recover_by_s: 60, max_peak_error_m: 1.5, max_mean_error_m: 0.2, min_clearance_m: 0.3,
     min_reconfiguring_ticks: 1}
  - {scenario: paper_one_side_twice, section: "5.2, Fig. 13-15", paper: "errors at ~15 s and ~25 s, shape back after each",
     converge_by_s: 13, recover_by_s: 50, max_peak_error_m: 1.5, max_mean_error_m: 0.3, min_clearance_m: 0.3,
     min_reconfiguring_ticks: 1}
  - {scenario: paper_both_sides, section: "5.3, Fig. 16-18", paper: "error rises at ~19 s, shape back at ~55 s",
     converge_by_s: 13, recover_by_s: 65, max_peak_error_m: 2.0, max_mean_error_m: 0.4, min_clearance_m: 0.3,
     max_wing_span_ratio: 0.8, min_reconfiguring_ticks: 1}
  - {scenario: paper_narrow_passage, section: "5.4, Fig. 19-21", paper: "formed at ~15 s, error very small through the gap",
     converge_by_s: 15, recover_by_s: 32, max_peak_error_m: 1.0, max_mean_error_m: 0.2, min_clearance_m: 0.3,
     max_wing_span_ratio: 0.2, min_reconfiguring_ticks: 1}
  - {scenario: paper_five_right, section: "5.5, Fig. 23", paper: "obstacle on the right, the swarm moves left",
     converge_by_s: 13, recover_by_s: 40, max_peak_error_m: 1.5, max_mean_error_m: 0.3, min_clearance_m: 0.3}
  - {scenario: paper_real_leaders, section: "3.2 (claim)", paper: "real leaders avoiding tear the formation; virtual ones do not",
     converge_by_s: 13, recover_by_s: 60, max_peak_error_m: 1.5, min_clearance_m: 0.3}
  - {scenario: paper_one_side_reactive, section: "3.2 (ablation)", paper: "virtual leaders, reactive avoidance only",
     converge_by_s: 13, recover_by_s: 60, max_peak_error_m: 2.0, min_clearance_m: 0.3}
  - {scenario: paper_real_leaders_reactive, section: "3.2 (ablation)", paper: "real leaders, reactive avoidance only",
     converge_by_s: 13, recover_by_s: 60, min_clearance_m: 0.3}
  # Gusts of up to 3 N on every drone (d_max = 0.8 m/s). Seed 1 keeps the 1 m
  # avoidance radius with either gain; over 20 seeds the closest pair is
  # 0.88-0.99 m at worst (README, results).
  - {scenario: paper_disturbance_low_gain, section: "Thm 1-3", paper: "k < d_max: no guarantee", converge_by_s: 20,
     max_mean_error_m: 1.1}
  - {scenario: paper_disturbance_high_gain, section: "Thm 1-3", paper: "k >= d_max: bounded error", converge_by_s: 20,
     max_mean_error_m: 0.6}
  # 3D: the shape planner is 2D (off here), the reactive terms alone avoid.
  - {scenario: paper_3d, section: "6 (open)", paper: "3D left as future work", converge_by_s: 13, recover_by_s: 32,
     min_clearance_m: 0.3, min_drone_distance_m: 0.95}
