# Paper Thm 1-3: bounded disturbance, robust gain above d_max, over 20 seeds.
# The seed varies the start (start.from_nominal: each drone's jitter), the
# range sensor's noise draws and the disturbance's directions and phases.
# Everything else is the scenario file's, read when the sweep runs.
#   tools/swarm-sweep config/sweeps/paper_disturbance_high_gain.yaml --out runs/sweeps/paper_disturbance_high_gain
sweep:
  name: paper_disturbance_high_gain_seeds
  scenario: ../scenarios/paper_disturbance_high_gain.yaml
  seeds: {from: 1, to: 20}
