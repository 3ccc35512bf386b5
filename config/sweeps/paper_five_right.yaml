# Paper 5.5, Fig. 23: five drones, an obstacle on the right, over 20 seeds.
# The seed varies the start (start.from_nominal: each drone's jitter) and the
# range sensor's noise draws (sensor.noise_std_m).
# Everything else is the scenario file's, read when the sweep runs.
#   tools/swarm-sweep config/sweeps/paper_five_right.yaml --out runs/sweeps/paper_five_right
sweep:
  name: paper_five_right_seeds
  scenario: ../scenarios/paper_five_right.yaml
  seeds: {from: 1, to: 20}
