# Paper 5.3, Fig. 16-18: obstacles on both sides, over 20 seeds.
# The seed varies the start (start.from_nominal: each drone's jitter) and the
# range sensor's noise draws (sensor.noise_std_m).
# Everything else is the scenario file's, read when the sweep runs.
#   tools/swarm-sweep config/sweeps/paper_both_sides.yaml --out runs/sweeps/paper_both_sides
sweep:
  name: paper_both_sides_seeds
  scenario: ../scenarios/paper_both_sides.yaml
  seeds: {from: 1, to: 20}
