# A known narrow passage (paper section 5.4, Fig. 19): the formation passes
# only by shearing/scaling into a line ("one" formation) along the flight
# direction, then returns to its shape.
# Units: metres. Frame W: x forward (flight direction), y left, z up.
# Formations start near (0, 0, 2), about 3 m wide, and fly along +x at 2 m.
#
# Two full-height blocks across the whole world width, x in [20, 24], z in [0, 6]:
#   left  y in [0.9, 15], right y in [-15, -0.9].
# The only opening is the channel y in [-0.9, 0.9] (1.8 m wide, 4 m long) on
# the centre line y = 0: one 0.78 m drone passes with 0.51 m to each wall;
# two abreast 1.6 m apart (the formation's closest spacing) would not fit.
world:
  bounds: {min: [-10, -15, 0], max: [70, 15, 6]}   # [m]
  resolution: 0.1                                  # [m]
  obstacles:
    - {type: box, center: [22, 7.95, 3], size: [4, 14.1, 6]}
    - {type: box, center: [22, -7.95, 3], size: [4, 14.1, 6]}
