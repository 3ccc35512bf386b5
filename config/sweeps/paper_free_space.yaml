# Paper 5.1, Fig. 7-9: formation in free space, over 20 seeds.
# The seed varies the start (start.from_nominal: each drone's jitter) and the
# range sensor's noise draws (sensor.noise_std_m).
# Everything else is the scenario file's, read when the sweep runs.
#   tools/swarm-sweep config/sweeps/paper_free_space.yaml --out runs/sweeps/paper_free_space
sweep:
  name: paper_free_space_seeds
  scenario: ../scenarios/paper_free_space.yaml
  seeds: {from: 1, to: 20}
