# robosoccer experiment rspso2020 --config configs/rspso2020.yaml --workers 2
# Seed 000's distances, 100 shots each at five angles, on an empty goal and against every shipped keeper;
# then RSPSO vs plain PSO vs pyswarms over 30 seeds on the test functions and the aiming objective.
seed: 2020
distances_m: [0.15, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0]
angles_deg: [-60, -30, 0, 30, 60]
shots_per_distance: 100
chunk: 20
opponents: [empty, keeper_rules, keeper_q, keeper_dqn, keeper_learned]
keeper_room_m: 0.45
max_cycles: 900
striker:
  budget: 300
  particles: 10
  min_power: 0.4
optimisers:
  seeds: 30
  functions: [sphere, rosenbrock, rastrigin, ackley]
  dims: [2, 5, 10]
  budget_per_dim: 500
  particles: 20
  aiming_situations: 20
