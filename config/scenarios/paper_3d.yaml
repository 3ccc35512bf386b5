# The 3D case the paper leaves open (section 6): a two-layer prism formation
# (config/formations/prism8.yaml at scale 1.5: 1.5 m between layers) flies
# through unknown obstacles at several heights (config/worlds/obstacles_3d.yaml):
# a low bar at x = 12 (z in [1.4, 2.0]) under which the bottom layer cannot
# pass, so it climbs, and a high bar at x = 20 (z in [4.0, 4.6]) over which the
# top layer cannot pass, so it descends. Every drone senses up and down: a
# 64-beam sphere pattern (Fibonacci) of 2 m range. Four leaders, none
# coplanar (3 in the bottom layer, 1 above): agent 1 is the pilot, 2, 3 and
# 5 are virtual, 4, 6, 7, 8 follow. The route stops before the slot at
# x = 28 (it stops between the two, out of sensing range of both), which
# needs a planned flattening (a known-passage maneuver, as in
# paper_narrow_passage.yaml).
#
# The pilot's slot is the bottom front-left corner (r_1 = (1, 1, 0)), so its
# route runs at y = 1.5 to centre the formation on y = 0, at the bottom
# layer's height z = 2.2 (the top layer at 3.7).
scenario:
  name: paper_3d
  description: "3D: a two-layer prism formation passes a low and a high bar, sensing up and down."
  formation: ../formations/prism8.yaml
  world: ../worlds/obstacles_3d.yaml
  airframe: ../airframes/iris.yaml
  duration_s: 35            # [s]
  seed: 1
  mode: lockstep
  roles: {pilot: 1, virtual: [2, 3, 5], successors: [2]}
  start:
    # On the ground, 2 m apart (virtual entries are unused).
    positions: [[2, 2, 0], [2, -2, 0], [-2, 2, 0], [-2, -2, 0], [0, 2, 0], [0, -2, 0], [-4, 2, 0], [-4, -2, 0]]
  mission:
    altitude_m: 2.2         # [m] the bottom layer (3D: z offsets come from the shape)
    takeoff_s: 6.0          # [s]
    cruise_speed_mps: 1.5   # [m/s]
    waypoints: [[4, 1.5, 2.2], [25.5, 1.5, 2.2]]   # [m] the pilot's slot route
    shape:
      - {t_s: 0, scale: [1.5, 1.5, 1.5]}
  control:
    follower: {law: theorem3, alpha: 1.0, k_robust: 0.05, boundary_layer_m: 0.1, max_speed_mps: 5.0, max_accel_mps2: 4.0}
    avoidance: {sensing_radius_m: 2.0, warning_radius_m: 1.0, k_obstacle: 0.6, k_collision: 0.2, k_reconfiguration: 0.0}
    # The obstacle cap acts from 0.4 m, more gently (0.6/s; defaults 0.3 m,
    # 0.8/s): with the defaults the drones came to 0.25 m of the blocks, with
    # these they keep 0.51 m (swarm-tune, seeds 1-12).
    safety: {obstacle_margin_m: 0.4, obstacle_gain_per_s: 0.6}
    vehicle: {velocity_gain: 2.5, altitude_gain: 6.0, altitude_damping: 4.0, max_accel_mps2: 4.0}
  sensor: {pattern: sphere, beams: 64, max_range_m: 2.0, noise_std_m: 0.01}
  metrics: {tolerance_m: 0.3, hold_s: 2.0}
