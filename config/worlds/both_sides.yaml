# Obstacles on one side, then on both sides (paper section 5.3, Fig. 16):
# first the whole swarm moves away from a one-sided block, then two walls
# funnel the corridor down so that the wings must contract towards the
# centre line, pass, and spread again after it.
# Units: metres. Frame W: x forward (flight direction), y left, z up.
# Formations start near (0, 0, 2), 3 m wide (the paper's shape at scale 1.5:
# y in [-1.5, 1.5]), and fly along +x at 2 m altitude, 1 m/s.
#
# Obstacle 1: left block, x in [18.5, 22.5], y in [0.8, 3.8], z in [0, 4]: seen
#   from x = 16.5, t ~ 19 s (the paper's error rises at ~19 s).
# Obstacles 2 and 3: two walls (0.3 m thick, 4 m high) mirrored about y = 0:
#   from (28, +-3.8) to (34, +-2.15) (the funnel), then straight to (46, +-2.15):
#   a 4.0 m wide corridor (faces at y = +-2.0) for a shape 3 m wide flown by
#   Iris-class drones (0.78 m across) kept 0.6 m off surfaces (4.98 m needed):
#   the wings contract to pass. The last drone leaves it at t ~ 53 s (the
#   paper's shape is back at ~55 s).
world:
  bounds: {min: [-10, -15, 0], max: [80, 15, 6]}   # [m]
  resolution: 0.1                                  # [m]
  obstacles:
    - {type: box, center: [20.5, 2.3, 2], size: [4, 3, 4]}
    - {type: wall, from: [28, 3.8], to: [34, 2.15], thickness: 0.3, height: 4}
    - {type: wall, from: [34, 2.15], to: [46, 2.15], thickness: 0.3, height: 4}
    - {type: wall, from: [28, -3.8], to: [34, -2.15], thickness: 0.3, height: 4}
    - {type: wall, from: [34, -2.15], to: [46, -2.15], thickness: 0.3, height: 4}
