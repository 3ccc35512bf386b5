# Five physical drones for the paper's section 5.5 (RflySim, Fig. 23): the
# pilot flies in the middle, at the apex of a V, two followers on each wing.
# In 2D the affine map needs d + 1 = 3 leaders, so two virtual leaders
# ("auxiliary computing nodes"; section 5.5: "the number of virtual drones can
# be appropriately increased") are placed ahead of the pilot, where no drone
# flies. Agent 1 is the pilot, 2-3 virtual, 4-7 the physical followers. At
# scale 1.5 every two drones of different wings (the pilot is on neither) are
# at least 2.1 m apart, outside the 2 m sensing radius in which eq. 16 pushes.
# Edges: every pair (seven agents, so every agent hears every other; a sparser
# graph left Omega_ff's smallest eigenvalue at 0.015 and the followers lagged
# their places by 0.1-0.15 m at 1 m/s); the stress is designed
# (swarm-stress config/formations/five7.yaml).
formation:
  name: five7
  dimension: 2
  nominal: [[0, 0], [1, 1], [1, -1], [-1, 1], [-1, -1], [-2, 2], [-2, -2]]   # [m], x forward, y left
  leaders: [1, 2, 3]
  edges: [[1,2], [1,3], [1,4], [1,5], [1,6], [1,7], [2,3], [2,4], [2,5], [2,6], [2,7], [3,4], [3,5], [3,6], [3,7], [4,5], [4,6], [4,7], [5,6], [5,7], [6,7]]
