# The paper's central claim (sections 3.2 and 5), the control run: the
# obstacle scenario of paper_one_side.yaml flown with three REAL leaders
# (agents 1-3 all physical; 2 and 3 track their affine targets with the
# leader law of Corollary 1 and avoid obstacles themselves) instead of one
# real pilot plus two virtual leaders. A real leader that swerves around the
# obstacle bends the leaders' triangle out of affine shape, and through the
# stress matrix every follower's target with it: compare the formation error
# during avoidance with paper_one_side.yaml (swarm-report, README results).
# Everything else as paper_one_side.yaml, the pilot's planner included (it
# moves the leaders' targets away from the block, so the real leaders meet
# it less than they would with scripted targets); paper_real_leaders_reactive
# and paper_one_side_reactive are the same pair with the planner off.
scenario:
  name: paper_real_leaders
  description: "Control run for the virtual-leader claim: the one-sided obstacle with three real leaders."
  formation: ../formations/paper7.yaml
  world: ../worlds/one_side.yaml
  airframe: ../airframes/iris.yaml
  duration_s: 75            # [s]
  seed: 1
  mode: lockstep
  roles: {pilot: 1, virtual: [], successors: [2]}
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
    planner: {enabled: true}
    vehicle: {velocity_gain: 2.5, altitude_gain: 6.0, altitude_damping: 4.0, max_accel_mps2: 4.0}
  sensor: {pattern: ring, beams: 32, max_range_m: 2.0, noise_std_m: 0.01}
  metrics: {tolerance_m: 0.2, hold_s: 2.0}
