# Paper section 5.2 (figures 10-12): an unknown obstacle on one side.
# The paper's 7 agents (1 pilot, 2 virtual leaders, 4 followers) take off
# from an irregular start, form the shape, and meet a long block on the left
# of the corridor (x in [19.5, 45], y in [0.8, 3.8]; config/worlds/one_side.yaml)
# that nobody knows in advance: the drones see it only with their 2 m range
# sensors. The pilot's shape planner (control.planner) moves the route to the
# free side as soon as the pilot sees the block; because the virtual leaders
# are placed from the pilot's actual position, the whole formation moves with
# it, passes, and comes back to the centre line in shape.
#   paper: error rises at ~20 s   here: the pilot sees the block at t ~ 20 s
#   paper: shape back at ~55 s    here: the last drone leaves it at t ~ 53 s
#
# Choices the paper does not state (same as paper_free_space.yaml unless
# said): cruise 1 m/s (the paper's timing; at 2 m/s the 3 m wide formation has
# 1.5 s between the pilot seeing the block and the wing reaching it); obstacle
# gain k_o = 0.3 m^3/s within the 2 m sensing radius (a drone 1 m from a face
# is pushed at 0.23 m/s: a safety term, the planner keeps the drones 0.6 m off
# surfaces); the same-wing reconfiguration term of eq. 17 with k_r = 0.5.
scenario:
  name: paper_one_side
  description: "Paper 5.2: the formation meets an unknown obstacle on one side, moves away from it in shape, passes and re-forms."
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
    avoidance: {sensing_radius_m: 2.0, warning_radius_m: 1.0, k_obstacle: 0.3, k_collision: 0.2, k_reconfiguration: 0.5}
    planner: {enabled: true}
    vehicle: {velocity_gain: 2.5, altitude_gain: 6.0, altitude_damping: 4.0, max_accel_mps2: 4.0}
  sensor: {pattern: ring, beams: 32, max_range_m: 2.0, noise_std_m: 0.01}
  metrics: {tolerance_m: 0.2, hold_s: 2.0}
