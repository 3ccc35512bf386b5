# Five physical drones for the paper's section 5.5 (RflySim, Fig. 23): the
# pilot flies in the middle of a shallow V, two followers on each wing. In 2D
# the affine map needs d + 1 = 3 leaders, so two virtual leaders ("auxiliary
# computing nodes", section 5.5: "the number of virtual drones can be
# appropriately increased") are placed ahead of the pilot, where no drone
# flies. Agent 1 is the pilot, 2-3 virtual, 4-7 the physical followers.
# Edges: the leader triangle, every inner follower to all three leaders and
# to its outer neighbour, each outer follower to the pilot, the virtual leader
# on its side and the other wing's outer follower; the stress is designed
# (swarm-stress config/formations/five7.yaml).
formation:
  name: five7
  dimension: 2
  nominal: [[0, 0], [0.8, 1], [0.8, -1], [-0.6, 1], [-0.6, -1], [-1.2, 2], [-1.2, -2]]   # [m], x forward, y left
  leaders: [1, 2, 3]
  edges: [[1, 2], [1, 3], [2, 3], [1, 4], [2, 4], [3, 4], [1, 5], [2, 5], [3, 5], [4, 6], [5, 7], [1, 6], [1, 7],
          [2, 6], [3, 7], [6, 7], [4, 5]]
