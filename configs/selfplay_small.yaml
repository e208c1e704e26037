# A self-play run in a minute or two (the tests' size): robosoccer selfplay --config configs/selfplay_small.yaml
seed: 0
phases: 3
duels_per_phase: 4
batch_duels: 2
eval_duels: 2
final_eval_duels: 2
max_cycles: 300
keeper:
  learner: keeper_q
validation_duels: 1
