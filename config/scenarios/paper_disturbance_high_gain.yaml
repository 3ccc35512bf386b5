# Theorems 1-3's robust term against a bounded disturbance, above d_max:
# the same 3 N wind (d_max = 0.8 m/s through the velocity loop, see
# paper_disturbance_low_gain.yaml) with k = 1.2 m/s >= d_max, the paper's
# condition for its Lyapunov bound. A 0.6 m boundary layer replaces sign():
# thinner layers make the robust term a stiff gain (k / phi) that the
# vehicle's velocity loop cannot follow, and it then chatters. Free space.
scenario:
  name: paper_disturbance_high_gain
  description: "Bounded wind-like disturbance (up to 3 N, d_max 0.8 m/s) with the robust gain above d_max (k = 1.2 m/s)."
  formation: ../formations/paper7.yaml
  world: ../worlds/free.yaml
  airframe: ../airframes/iris.yaml
  duration_s: 40            # [s]
  seed: 1
  mode: lockstep
  roles: {pilot: 1, virtual: [2, 3], successors: [2]}
  start:
    from_nominal: {scale: 2.2, jitter_m: 0.6, offset: [0, 0]}
  mission:
    altitude_m: 2.0         # [m]
    takeoff_s: 6.0          # [s]
    cruise_speed_mps: 2.0   # [m/s]
    waypoints: [[5, 0], [55, 0]]   # [m] along the centre line y = 0
    shape:
      - {t_s: 0, scale: [1.5, 1.5]}
  control:
    follower: {law: theorem3, alpha: 1.0, k_robust: 1.2, boundary_layer_m: 0.6, max_speed_mps: 5.0, max_accel_mps2: 4.0}
    avoidance: {sensing_radius_m: 2.0, warning_radius_m: 1.0, k_obstacle: 0.6, k_collision: 0.2, k_reconfiguration: 0.0}
    # The drone-drone cap keeps 0.5 m between bodies instead of 0.1 m: a gust
    # (2 m/s^2 on this airframe) moves a drone ~0.2 m within the velocity
    # loop's 0.4 s, and with 0.1 m two drones touched in 2-3 of 20 seeds.
    safety: {drone_margin_m: 0.5}
    vehicle: {velocity_gain: 2.5, altitude_gain: 6.0, altitude_damping: 4.0, max_accel_mps2: 4.0}
  disturbance: {max_force_N: 3.0, period_s: 6.0}   # [N], [s]
  sensor: {pattern: ring, beams: 32, max_range_m: 2.0, noise_std_m: 0.01}
  metrics: {tolerance_m: 0.6, hold_s: 2.0}   # the wind keeps the error near 0.5 m
