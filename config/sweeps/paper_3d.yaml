# Paper 6 (open): 3D, a two-layer prism past a low and a high bar, over 20 seeds.
# The scenario gives fixed start positions, so here the seed varies only the
# range sensor's noise (sensor.noise_std_m) draws.
# Everything else is the scenario file's, read when the sweep runs.
#   tools/swarm-sweep config/sweeps/paper_3d.yaml --out runs/sweeps/paper_3d
sweep:
  name: paper_3d_seeds
  scenario: ../scenarios/paper_3d.yaml
  seeds: {from: 1, to: 20}
