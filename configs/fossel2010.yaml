# robosoccer experiment fossel2010 --config configs/fossel2010.yaml --workers 2
# The paper's sizes: 100 shots to compare the action selections, 1000 training shots, 400 evaluation shots.
seed: 2010
compare_shots: 100
compare_runs: 5              # (a) repeated with new shots and seeds
train_episodes: 1000
dqn_episodes: 1000
eval_shots: 400
eval_chunk: 50
validation_shots: 50      # (b): each learner keeps its best checkpoint on 50 held-out validation shots ...
validation_every: 100     # ... checked every 100 training shots
perceptions: [truth, noisy]
max_cycles: 240
