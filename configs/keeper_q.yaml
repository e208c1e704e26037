# robosoccer train keeper --config configs/keeper_q.yaml
# Fossel 2010's Q-learning keeper on launched shots: section 5.1's parameters, softmax.
agent: keeper_q
episodes: 1000
seed: 0
shot_seed: 1
checkpoint_every: 50
max_cycles: 240          # 4 s per shot at 60 Hz; a shot not in by then is kept out
env:
  perception:
    mode: truth          # truth | noisy | camera
q:
  alpha: 0.5
  gamma: 0.5
  alpha_schedule: constant
  selection: softmax     # softmax | epsilon_greedy | epsilon_soft
  epsilon: 0.1
  tau: 0.5
