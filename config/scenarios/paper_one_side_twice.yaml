# Paper section 5.2, second variant (figures 13-15): two unknown one-sided
# obstacles in a row, the first on the left (x in [14.5, 17.5]), the second
# on the right (x in [29, 35]) of the corridor (config/worlds/one_side_twice.yaml).
# The pilot's planner moves the formation right past the first, then left
# past the second.
#   paper: error rises at ~15 s   here: the pilot sees block 1 at t ~ 15 s
#   paper: and again at ~25 s     here: the pilot sees block 2 at t ~ 30 s (closer
#                                 blocks leave the formation no room to cross over)
# Gains and choices as paper_one_side.yaml.
scenario:
  name: paper_one_side_twice
  description: "Paper 5.2 (Fig. 13): two one-sided unknown obstacles in a row; the swarm avoids each and re-forms."
  formation: ../formations/paper7.yaml
  world: ../worlds/one_side_twice.yaml
  airframe: ../airframes/iris.yaml
  duration_s: 55            # [s]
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
    avoidance: {sensing_radius_m: 2.0, warning_radius_m: 1.0, k_obstacle: 0.3, k_collision: 0.2, k_reconfiguration: 0.5}
    planner: {enabled: true, sensed_extent_m: 6.0}   # short blocks: their continuation would meet the next one
    vehicle: {velocity_gain: 2.5, altitude_gain: 6.0, altitude_damping: 4.0, max_accel_mps2: 4.0}
  sensor: {pattern: ring, beams: 32, max_range_m: 2.0, noise_std_m: 0.01}
  metrics: {tolerance_m: 0.2, hold_s: 2.0}
