# Paper 5.2, Fig. 13-15: two one-sided obstacles in a row, over 20 seeds.
# The seed varies the start (start.from_nominal: each drone's jitter) and the
# range sensor's noise draws (sensor.noise_std_m).
# Everything else is the scenario file's, read when the sweep runs.
#   tools/swarm-sweep config/sweeps/paper_one_side_twice.yaml --out runs/sweeps/paper_one_side_twice
sweep:
  name: paper_one_side_twice_seeds
  scenario: ../scenarios/paper_one_side_twice.yaml
  seeds: {from: 1, to: 20}
