# Obstacle on one side of the flight corridor (paper section 5.2, Fig. 10):
# the swarm moves to the free side (-y), passes, and re-forms after it.
# Units: metres. Frame W: x forward (flight direction), y left, z up.
# Formations start near (0, 0, 2), 3 m wide (the paper's shape at scale 1.5:
# y in [-1.5, 1.5]), and fly along +x at 2 m altitude.
#
# Obstacle: a long block on the left, x in [19.5, 45], y in [0.8, 3.8], z in [0, 4].
#   Its inner face at y = +0.8 lies 0.7 m inside the left wing (y = +1.5), so
#   the formation must move right; the pilot's 2 m ring sensor sees its corner
#   from x = 17.5. At the paper scenarios' 1 m/s that is t ~ 20 s (the paper's
#   error rises at ~20 s); the last drone leaves it at t ~ 53 s (the paper's
#   shape is back at ~55 s). Nothing on the right side.
world:
  bounds: {min: [-10, -15, 0], max: [90, 15, 6]}   # [m]
  resolution: 0.1                                  # [m]
  obstacles:
    - {type: box, center: [32.25, 2.3, 2], size: [25.5, 3, 4]}
