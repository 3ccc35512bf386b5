# The obstacle experiments of the README's results table and the
# virtual-vs-real-leaders ablation (with the shape planner and reactive
# only), 8 scenarios x 20 seeds = 160 lockstep runs; DIR/results.md has the
# per-scenario mean, standard deviation and 95% interval:
#   tools/swarm-sweep config/sweeps/obstacle_experiments.yaml --out runs/sweeps/obstacle_experiments --no-plots --drop-logs
# The seed varies each drone's start jitter and the range sensor's noise.
sweep:
  name: obstacle_experiments
  description: "The obstacle experiments and the virtual-vs-real ablation, 20 seeds each."
  seeds: {from: 1, to: 20}
  axes:
    scenario:
      - ../scenarios/paper_one_side.yaml
      - ../scenarios/paper_one_side_twice.yaml
      - ../scenarios/paper_both_sides.yaml
      - ../scenarios/paper_narrow_passage.yaml
      - ../scenarios/paper_five_right.yaml
      - ../scenarios/paper_real_leaders.yaml
      - ../scenarios/paper_one_side_reactive.yaml
      - ../scenarios/paper_real_leaders_reactive.yaml
