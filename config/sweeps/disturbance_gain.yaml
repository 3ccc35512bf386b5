# Theorems 1-3's robust term against the same bounded disturbance, with the
# gain below d_max (paper_disturbance_low_gain, k = 0.2 m/s) and above it
# (paper_disturbance_high_gain, k = 1.2 m/s), 20 seeds each (the seed also
# draws the disturbance's directions and phases).
#   tools/swarm-sweep config/sweeps/disturbance_gain.yaml --out runs/sweeps/disturbance_gain
sweep:
  name: disturbance_gain
  description: "Robust gain below vs above d_max under the same bounded disturbance, 20 seeds each."
  seeds: {from: 1, to: 20}
  axes:
    scenario:
      - ../scenarios/paper_disturbance_low_gain.yaml
      - ../scenarios/paper_disturbance_high_gain.yaml
