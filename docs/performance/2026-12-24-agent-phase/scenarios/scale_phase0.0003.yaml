# Scale runs: a 2D grid formation that `--agents N` resizes (swarm-launch
# config/scenarios/scale_grid.yaml --agents 100). The generator lays out N
# agents on a grid (spacing 2.5 m), braces every cell with both diagonals (a
# universally rigid framework), makes the middle of the front row the pilot
# and its two corners virtual leaders, and starts everyone on the ground,
# jittered. The formation takes off and flies 30 m along +x through free
# space with range sensing on.
scenario:
  name: scale_grid
  description: "N-agent grid formation (scale sweep): take off, form, fly along +x."
  world: ../../../../config/worlds/free.yaml
  airframe: ../../../../config/airframes/iris.yaml
  duration_s: 20
  seed: 3
  timing: {agent_phase_step_s: 0.0003}
  mode: realtime
  scale: {generator: grid2d, spacing_m: 2.5, start_jitter_m: 0.4, default_agents: 25, leader_spacing: 3}
  mission:
    altitude_m: 2.0
    takeoff_s: 5.0
    cruise_speed_mps: 1.5
    waypoints: [[30, 0]]
  control:
    follower: {law: theorem3, alpha: 1.0, k_robust: 0.05, boundary_layer_m: 0.1, max_speed_mps: 5.0, max_accel_mps2: 4.0}
    avoidance: {sensing_radius_m: 2.0, warning_radius_m: 1.0, k_obstacle: 0.6, k_collision: 0.2, k_reconfiguration: 0.0}
  sensor: {pattern: ring, beams: 32, max_range_m: 2.0}
  metrics: {tolerance_m: 0.5, hold_s: 2.0}
