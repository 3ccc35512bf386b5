# One-sided obstacles met twice (paper section 5.2, Fig. 13): the swarm avoids
# the first, then meets a second one on the other side and avoids it again.
# Units: metres. Frame W: x forward (flight direction), y left, z up.
# Formations start near (0, 0, 2), 3 m wide (y in [-1.5, 1.5] at scale 1.5),
# and fly along +x at 2 m altitude, 1 m/s.
#
# Obstacle 1: left block,  x in [14.5, 17.5], y in [0.8, 3.8],   z in [0, 4]
#   (inner face y = +0.8: the swarm moves right). The pilot sees it from
#   x = 12.5, t ~ 15 s (the paper: ~15 s).
# Obstacle 2: right block, x in [29, 35], y in [-3.8, -0.8], z in [0, 4]
#   (inner face y = -0.8: the swarm moves left). Seen from x = 27, t ~ 30 s
#   (the paper: ~25 s). Closer than this, the pilot would have to be left of
#   block 2 while its tail (4.5 m behind) is still right of block 1: the
#   11.5 m between them are the formation's length, twice the clearance and
#   the 4.5 m the formation needs to move 3.4 m sideways.
world:
  bounds: {min: [-10, -15, 0], max: [70, 15, 6]}   # [m]
  resolution: 0.1                                  # [m]
  obstacles:
    - {type: box, center: [16, 2.3, 2], size: [3, 3, 4]}
    - {type: box, center: [32, -2.3, 2], size: [6, 3, 4]}
