# A small budget of the same experiment, for CI and a first look (about a minute on two cores).
seed: 2010
compare_shots: 8
compare_runs: 2
train_episodes: 8
dqn_episodes: 8
eval_shots: 12
eval_chunk: 6
validation_shots: 2
validation_every: 4
perceptions: [truth, noisy]
max_cycles: 240
dqn:
  learn_starts: 10
