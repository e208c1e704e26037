# The shipped learned kick (policies/kick_q.npz):
#   robosoccer train kick --config configs/kick_policy.yaml --out runs/kick_policy_seed0
#   python scripts/ship_kick.py --run runs/kick_policy_seed0
# Claes 2009's MDP and set-up with Q-learning, epsilon-greedy (0.1, decaying 0.5% per episode), alpha 0.9
# constant, gamma 0.9: in 400-episode probes (seed 0) it learned a kick that keeps the robot standing in
# most episodes, where softmax with tau 1 kept trying the 80 moves' unvisited values and fell (Q-learning:
# every one of its last 100 episodes). The policy is the checkpoint whose greedy replays earned most
# (5 replays every 25 episodes).
# Seeds 2 and 3 with this config never found a standing kick in 600 episodes; seed 0 did by episode 150.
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
