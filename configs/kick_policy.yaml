# The shipped learned kick (policies/kick_q.npz):
#   robosoccer train kick --config configs/kick_policy.yaml --out runs/kick_policy
#   python scripts/ship_kick.py --run runs/kick_policy
# Claes 2009's MDP and set-up; the setting that learned best in our simulator's claes2009 grid
# (Q-learning, epsilon-greedy from 0.1 decaying 0.5% per episode, alpha 0.9 constant, gamma 0.9), trained
# longer than the paper's 400 episodes. The policy is the checkpoint whose greedy replays earned most.
episodes: 600
seed: 0
checkpoint_every: 25
validation_episodes: 5
validation_every: 25
learner:
  algorithm: q_learning
  selection: epsilon_greedy
  epsilon: 0.1
  epsilon_decay: 0.005
  alpha: 0.9
  alpha_schedule: constant
  gamma: 0.9
