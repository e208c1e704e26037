# A small budget of the same experiment, for CI and a first look (about a minute on two cores).
seed: 2020
distances_m: [0.15, 1.5]
angles_deg: [-30, 0, 30]
shots_per_distance: 3
chunk: 3
opponents: [empty, keeper_rules]   # the full config has every shipped keeper
max_cycles: 600
striker:
  budget: 60
optimisers:
  seeds: 3
  functions: [sphere, rastrigin]
  dims: [2]
  budget_per_dim: 60
  particles: 6
  aiming_situations: 2
