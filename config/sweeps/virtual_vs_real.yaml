# The virtual-leader ablation (paper section 3.2's claim): the same unknown
# one-sided obstacle flown with one pilot plus two virtual leaders
# (paper_one_side) and with three real leaders (paper_real_leaders), each
# over the same 20 seeds, so the claim rests on 20 starts and noise draws
# each instead of one run; and the same pair with the shape planner off
# (the _reactive scenarios: every drone avoids on its own, the case the
# paper's argument is about; tests/experiments: experiment_virtual_leaders_claim).
# Compare the two rows of DIR/results.md: peak error avoiding and mean error
# once formed, with their 95% intervals.
#   tools/swarm-sweep config/sweeps/virtual_vs_real.yaml --out runs/sweeps/virtual_vs_real
sweep:
  name: virtual_vs_real
  description: "Virtual vs real leaders, with the planner and reactive only, 20 seeds each."
  seeds: {from: 1, to: 20}
  axes:
    scenario:
      - ../scenarios/paper_one_side.yaml
      - ../scenarios/paper_real_leaders.yaml
      - ../scenarios/paper_one_side_reactive.yaml
      - ../scenarios/paper_real_leaders_reactive.yaml
