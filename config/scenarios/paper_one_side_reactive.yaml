# The virtual-vs-real-leaders ablation without the shape planner: paper_one_side.yaml
# with control.planner off, so that every drone meets the block with its own
# reactive terms only (paper eqs. 14-17 and the safety cap), as in the
# paper's argument of section 3.2. Obstacle gain k_o = 0.6 m^3/s (with no
# planner to keep the drones off the block, the reactive term does all the
# avoiding). Compare paper_real_leaders_reactive.yaml.
scenario:
  name: paper_one_side_reactive
  description: "Ablation: paper_one_side with the planner off (reactive avoidance only); one real pilot and virtual leaders."
  formation: ../formations/paper7.yaml
  world: ../worlds/one_side.yaml
  airframe: ../airframes/iris.yaml
  duration_s: 75            # [s]
  seed: 1
  mode: lockstep
  roles: {pilot: 1, virtual: [2, 3], successors: [2]}
  start:
    from_nominal: {scale: 2.2, jitter_m: 0.6, offset: [0, 0]}
  mission:
    altitude_m: 2.0         # [m]
    takeoff_s: 6.0          # [s]
    cruise_speed_mps: 1.0   # [m/s]
    waypoints: [[5, 0], [80, 0]]   # [m] along the centre line y = 0
    shape:
      - {t_s: 0, scale: [1.5, 1.5]}
  control:
    follower: {law: theorem3, alpha: 1.0, k_robust: 0.05, boundary_layer_m: 0.1, max_speed_mps: 5.0, max_accel_mps2: 4.0}
    avoidance: {sensing_radius_m: 2.0, warning_radius_m: 1.0, k_obstacle: 0.6, k_collision: 0.2, k_reconfiguration: 0.5}
    vehicle: {velocity_gain: 2.5, altitude_gain: 6.0, altitude_damping: 4.0, max_accel_mps2: 4.0}
  sensor: {pattern: ring, beams: 32, max_range_m: 2.0, noise_std_m: 0.01}
  metrics: {tolerance_m: 0.2, hold_s: 2.0}
