# Paper 5.4, Fig. 19-21: a known narrow passage, over 20 seeds.
# The seed varies the start (start.from_nominal: each drone's jitter) and the
# range sensor's noise draws (sensor.noise_std_m).
# Everything else is the scenario file's, read when the sweep runs.
#   tools/swarm-sweep config/sweeps/paper_narrow_passage.yaml --out runs/sweeps/paper_narrow_passage
sweep:
  name: paper_narrow_passage_seeds
  scenario: ../scenarios/paper_narrow_passage.yaml
  seeds: {from: 1, to: 20}
