# Paper section 5.5 (figure 23, RflySim): five drones, the leader in the
# middle, an unknown obstacle on the right (x in [14, 17], y in [-3.5, -0.5];
# config/worlds/right_side.yaml). Five physical drones as the paper flies
# them: the pilot in the middle of a shallow V and two followers on each wing
# (config/formations/five7.yaml, at scale 1.5); the affine map needs three
# leaders in 2D, so two virtual leaders ("auxiliary computing nodes") fly
# ahead of the pilot, where no drone is. The pilot sees the block's inner
# face 0.5 m to its right, its planner moves the route left, the virtual
# leaders and so the whole formation follow, and every drone passes on the
# obstacle's left. The paper gives no times for this run.
scenario:
  name: paper_five_right
  description: "Paper 5.5: five physical drones, leader in the middle, an obstacle on the right; the swarm moves left."
  formation: ../formations/five7.yaml
  world: ../worlds/right_side.yaml
  airframe: ../airframes/iris.yaml
  duration_s: 45            # [s]
  seed: 1
  mode: lockstep
  roles: {pilot: 1, virtual: [2, 3], successors: [2]}
  start:
    from_nominal: {scale: 2.0, jitter_m: 0.5, offset: [0, 0]}
  mission:
    altitude_m: 2.0         # [m]
    takeoff_s: 6.0          # [s]
    cruise_speed_mps: 1.0   # [m/s]
    waypoints: [[5, 0], [55, 0]]   # [m] along the centre line y = 0
    shape:
      - {t_s: 0, scale: [1.5, 1.5]}
  control:
    follower: {law: theorem3, alpha: 1.0, k_robust: 0.05, boundary_layer_m: 0.1, max_speed_mps: 5.0, max_accel_mps2: 4.0}
    avoidance: {sensing_radius_m: 2.0, warning_radius_m: 1.0, k_obstacle: 0.3, k_collision: 0.2, k_reconfiguration: 0.5}
    planner: {enabled: true, max_offset_m: 5.0}
    vehicle: {velocity_gain: 2.5, altitude_gain: 6.0, altitude_damping: 4.0, max_accel_mps2: 4.0}
  sensor: {pattern: ring, beams: 32, max_range_m: 2.0, noise_std_m: 0.01}
  metrics: {tolerance_m: 0.2, hold_s: 2.0}
