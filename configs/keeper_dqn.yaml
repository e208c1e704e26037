# robosoccer train keeper --config configs/keeper_dqn.yaml
# The DQN keeper: the same actions and rewards as keeper_q, a network over the unbucketed view.
agent: keeper_dqn
episodes: 1000
seed: 0
shot_seed: 1
checkpoint_every: 50
max_cycles: 240
env:
  perception:
    mode: truth
dqn:
  hidden: [64, 64]
  gamma: 0.5
  learning_rate: 0.001
  epsilon_start: 0.5
  epsilon_end: 0.02
  epsilon_decay_episodes: 400
  updates_per_decision: 4
