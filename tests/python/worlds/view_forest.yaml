# swarm_view_world test (tests/python/swarm_view_world_test.py): the paper's
# free-space flight (config/scenarios/paper_free_space.yaml) beside a seeded
# forest that only the simulator's OctoMap holds (view_forest_world.yaml).
scenario:
  name: view_forest
  description: "swarm_view_world test: the paper formation beside a seeded forest."
  formation: ../../../config/formations/paper7.yaml
  world: view_forest_world.yaml
  airframe: ../../../config/airframes/iris.yaml
  duration_s: 40            # [s]
  seed: 1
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
