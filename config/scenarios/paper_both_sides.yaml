# Paper section 5.3 (figures 16-18): obstacles on both sides. A first block
# on the left (x in [18.5, 22.5]) makes the swarm move right; then two walls
# funnel the corridor from 7.6 m down to 4.0 m (faces at y = +-2.0 for
# x in [34, 46]; config/worlds/both_sides.yaml) for a formation 3 m wide of
# 0.78 m drones kept 0.6 m off surfaces: no shift clears both walls, so the
# pilot's planner contracts
# the shape across the route (the wings close in), the same-wing
# reconfiguration term (paper eq. 17, k_r) holds the spacing inside each wing
# while it does, and the shape spreads again after the corridor. No keyframes:
# the contraction comes from what the pilot senses.
#   paper: error rises at ~19 s   here: the pilot sees the first block at t ~ 19 s
#   paper: shape back at ~55 s    here: the last drone leaves the corridor at t ~ 53 s
# Gains and choices as paper_one_side.yaml.
scenario:
  name: paper_both_sides
  description: "Paper 5.3: obstacles on both sides; the wings contract through a 4.0 m corridor and spread again."
  formation: ../formations/paper7.yaml
  world: ../worlds/both_sides.yaml
  airframe: ../airframes/iris.yaml
  duration_s: 70            # [s]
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
    planner: {enabled: true, sensed_extent_m: 6.0}   # the corridor is seen all along: no long continuation
    vehicle: {velocity_gain: 2.5, altitude_gain: 6.0, altitude_damping: 4.0, max_accel_mps2: 4.0}
  sensor: {pattern: ring, beams: 32, max_range_m: 2.0, noise_std_m: 0.01}
  metrics: {tolerance_m: 0.2, hold_s: 2.0}
