# The README's results table over 20 seeds: every experiment of
# config/experiments.yaml (the paper's section 5 and the cases it leaves
# open), 12 scenarios x 20 seeds = 240 lockstep runs. DIR/results.md's
# "per point" table is the results table with mean, standard deviation and
# 95% interval per column. One command:
#   tools/swarm-sweep config/sweeps/paper_table.yaml --out runs/sweeps/paper_table
# The seed varies each drone's start jitter (start.from_nominal), the range
# sensor's noise draws and, in the disturbance runs, the disturbance's
# directions and phases (paper_3d starts from fixed positions: noise only).
# Each scenario alone: config/sweeps/<scenario>.yaml.
sweep:
  name: paper_table
  description: "The paper's experiments (README results table), each over 20 seeds."
  seeds: {from: 1, to: 20}
  axes:
    scenario:
      - ../scenarios/paper_free_space.yaml
      - ../scenarios/paper_one_side.yaml
      - ../scenarios/paper_one_side_twice.yaml
      - ../scenarios/paper_both_sides.yaml
      - ../scenarios/paper_narrow_passage.yaml
      - ../scenarios/paper_five_right.yaml
      - ../scenarios/paper_real_leaders.yaml
      - ../scenarios/paper_one_side_reactive.yaml
      - ../scenarios/paper_real_leaders_reactive.yaml
      - ../scenarios/paper_disturbance_low_gain.yaml
      - ../scenarios/paper_disturbance_high_gain.yaml
      - ../scenarios/paper_3d.yaml
