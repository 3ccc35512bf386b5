# Paper section 5.4 (figures 19-21): a KNOWN narrow passage passed by an
# affine transformation. Two full-height blocks across the corridor at
# x in [20, 24] leave one 1.8 m gap on the centre line (config/worlds/
# narrow_passage.yaml): one Iris-class drone (0.78 m) passes with 0.51 m to
# each wall, two abreast at the formation's closest spacing do not. The
# pilot is given the world map (control.planner.known_map), and its planner
# chooses the transformation from it instead of scripted keyframes: no shift
# or contraction of the shape fits the gap, so it turns the formation into a
# line (the paper's "one" formation): a shear plus a scaling of the shape (a
# one-way shear alone would make the symmetric drones collide, as the paper
# notes) that puts the five drones in file 1.6 m apart along the route, well
# outside the 1.0 m collision-avoidance radius, and back into the shape after
# the gap. The virtual leaders carry the transformation (they are placed from
# the pilot and A(t)); the followers track it.
#   paper: formed at ~15 s, error very small through the gap
# The obstacles are known and the transformation is planned around them, so
# the reactive terms are set low here: obstacle gain k_o = 0.1 (the gap's
# corners would otherwise push the file back at the entrance, a known
# weakness of potential-field repulsion in narrow passages); the safety cap
# keeps 0.2 m to surfaces with a stiff gain, and the planner 0.35 m, which
# leaves the file 0.16 m of lateral play in the gap. Measured over seeds
# 1-20 in one process: clearance 0.32-0.36 m, peak error 0.33-0.40 m.
scenario:
  name: paper_narrow_passage
  description: "Paper 5.4: the pilot's planner shears and scales the formation into a line to pass a known 1.2 m gap, then returns to the shape."
  formation: ../formations/paper7.yaml
  world: ../worlds/narrow_passage.yaml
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
    follower: {law: theorem3, alpha: 1.0, k_robust: 0.05, boundary_layer_m: 0.1, max_speed_mps: 5.0, max_accel_mps2: 4.0}
    avoidance: {sensing_radius_m: 2.0, warning_radius_m: 1.0, k_obstacle: 0.1, k_collision: 0.2, k_reconfiguration: 0.5}
    safety: {obstacle_margin_m: 0.2, obstacle_gain_per_s: 2.5}
    planner: {enabled: true, known_map: true, clearance_m: 0.35}
    vehicle: {velocity_gain: 2.5, altitude_gain: 6.0, altitude_damping: 4.0, max_accel_mps2: 4.0}
  sensor: {pattern: ring, beams: 32, max_range_m: 2.0, noise_std_m: 0.01}
  metrics: {tolerance_m: 0.2, hold_s: 2.0}
