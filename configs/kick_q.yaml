# robosoccer train kick --config configs/kick_q.yaml
# Claes 2009's best setting: Q-learning, softmax (tau 1), alpha 0.9 constant, gamma 0.9; 400 episodes
# from the paper's set-up (ball on the centre spot, robot 0.153 m behind it and 0.049 m to its right).
episodes: 400
seed: 0
checkpoint_every: 25
env:
  ball_spot: centre
  buckets: 10
  decision_hz: 30
  learner_steps: 45
learner:
  algorithm: q_learning
  selection: softmax
  tau: 1.0
  alpha: 0.9
  alpha_schedule: constant
  gamma: 0.9
