# swarm_view_world test: a seeded forest beside the paper formation's path,
# so that the world YAML has no shape swarm-view could draw (the trunks exist
# only in the simulator's OctoMap) and the followers on the +y side fly within
# range of the trunks (their beams hit) without having to avoid them.
# Units: metres. Frame W: x forward, y left, z up. The formation flies along
# +x with followers 4 and 6 at y ~ 1.2; trunks stand at y in [2.6, 3.3]
# (surface >= 2.3: within the 2 m range sensor, outside the 1 m warning radius).
world:
  bounds: {min: [-12, -8, 0], max: [30, 8, 5]}   # [m]
  resolution: 0.1                                # [m]
  obstacles:
    - type: forest
      seed: 19
      count: 4
      radius: [0.15, 0.3]      # [m]
      area_min: [3, 2.6]       # [m]
      area_max: [16, 3.3]      # [m]
      min_gap: 2.0             # [m] surface to surface
      z: [0, 4]                # [m]
