# Paper section 5.1 (figures 7-9): formation in free space.
# 7 agents: 1 pilot (physical), 2 virtual leaders (computing nodes, no body),
# 4 followers. They take off from an irregular start on the ground and form
# the target shape while the pilot holds, then fly 40 m along +x.
# The paper's tracking error reaches ~0 at about 13 s.
#
# Choices the paper does not state, and why:
#  - shape scale 1.5 (A = 1.5 I): the nominal shape has 1 m between
#    neighbours and an Iris-class drone has a 0.39 m body radius; at scale
#    1.5 the closest pair is 1.5 m apart (0.72 m between bodies) and the
#    formation is 4.5 m long and 3 m wide, what the shipped worlds expect.
#  - cruise 2 m/s (paper max 5 m/s), take-off hold 6 s.
#  - Theorem 3 law (time-varying leader velocity: the general case, paper
#    note 3) with alpha = 1 (paper), k_robust = 0.05 m/s with a 0.1 m
#    boundary layer (no disturbance here, so only a small robust term).
scenario:
  name: paper_free_space
  description: "Paper 5.1: 7 agents form the target shape in free space and fly along +x."
  formation: ../../../../config/formations/paper7.yaml
  world: ../../../../config/worlds/free.yaml
  airframe: ../../../../config/airframes/iris.yaml
  duration_s: 40            # [s]
  seed: 1
  timing: {agent_phase_step_s: 0.0005}
  mode: lockstep
  roles:
    pilot: 1
    virtual: [2, 3]
    successors: [2]
  start:
    # Irregular start on the ground: the nominal shape spread 2.2x around the
    # pilot's spot, each drone displaced up to 0.6 m (seeded).
    from_nominal: {scale: 2.2, jitter_m: 0.6, offset: [0, 0]}
  mission:
    altitude_m: 2.0         # [m]
    takeoff_s: 6.0          # [s] the pilot holds while the swarm climbs and forms
    cruise_speed_mps: 2.0   # [m/s]
    waypoint_radius_m: 0.5  # [m]
    waypoints: [[40, 0]]    # [m] pilot route
    shape:
      - {t_s: 0, scale: [1.5, 1.5]}
  control:
    follower: {law: theorem3, alpha: 1.0, k_robust: 0.05, boundary_layer_m: 0.1, max_speed_mps: 5.0, max_accel_mps2: 4.0}
    avoidance: {sensing_radius_m: 2.0, warning_radius_m: 1.0, k_obstacle: 0.6, k_collision: 0.2, k_reconfiguration: 0.0}
    vehicle: {velocity_gain: 2.5, altitude_gain: 6.0, altitude_damping: 4.0, max_accel_mps2: 4.0}
  sensor: {pattern: ring, beams: 32, max_range_m: 2.0, noise_std_m: 0.01}
  metrics:
    tolerance_m: 0.2        # [m] formation error (norm over the 4 followers) counted as formed
    hold_s: 2.0             # [s]
