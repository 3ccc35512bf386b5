# An example of a parameter sweep: the same-wing reconfiguration gain of the
# one-sided obstacle run (control.avoidance.k_reconfiguration, 0 in the
# scenario file) at 4 values x 10 seeds = 40 runs; DIR/plots/ has each
# metric against the gain with its mean and 95% interval.
#   tools/swarm-sweep config/sweeps/one_side_reconfiguration.yaml --out runs/sweeps/reconfiguration
sweep:
  name: one_side_reconfiguration
  scenario: ../scenarios/paper_one_side.yaml
  seeds: {from: 1, to: 10}
  axes:
    control.avoidance.k_reconfiguration: [0.0, 0.2, 0.5, 1.0]
