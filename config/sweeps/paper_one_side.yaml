# Paper 5.2, Fig. 10-12: an unknown obstacle on one side, over 20 seeds.
# The seed varies the start (start.from_nominal: each drone's jitter) and the
# range sensor's noise draws (sensor.noise_std_m).
# Everything else is the scenario file's, read when the sweep runs.
#   tools/swarm-sweep config/sweeps/paper_one_side.yaml --out runs/sweeps/paper_one_side
sweep:
  name: paper_one_side_seeds
  scenario: ../scenarios/paper_one_side.yaml
  seeds: {from: 1, to: 20}
