# Paper 3.2 (claim): the one-sided obstacle with three real leaders (control run), over 20 seeds.
# The seed varies the start (start.from_nominal: each drone's jitter) and the
# range sensor's noise draws (sensor.noise_std_m).
# Everything else is the scenario file's, read when the sweep runs.
#   tools/swarm-sweep config/sweeps/paper_real_leaders.yaml --out runs/sweeps/paper_real_leaders
sweep:
  name: paper_real_leaders_seeds
  scenario: ../scenarios/paper_real_leaders.yaml
  seeds: {from: 1, to: 20}
