# A reduced claes2009 grid for CI and a first look: 4 cells, 2 runs of 12 short episodes.
seed: 2009
runs: 2
episodes: 12
algorithms: [q_learning, sarsa]
selections: [softmax]
alphas: [0.9]
gammas: [0.9]
schedules: [decreasing, constant]
moving_average: 4
checkpoint_every: 5
env:
  learner_steps: 12
  roll_max_s: 3.0
