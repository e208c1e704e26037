# robosoccer train keeper_learned --config configs/keeper_learned.yaml --out runs/keeper_learned
# keeper_learned: tabular Q-learning over (posture, |impact offset|, time to the keeper's line), one
# policy for truth and noisy perception (training shots alternate them). Its shot lists (2521 training,
# 2522 validation) are its own, apart from fossel2010's (2012 training, 2015 validation, 2013 evaluation).
episodes: 1600
seed: 2520
shot_seed: 2521
perceptions: [truth, noisy]
checkpoint_every: 50
validation_shots: 50        # per perception, greedy, on target counted
validation_every: 200
validation_shot_seed: 2522
max_cycles: 240             # 4 s per shot at 60 Hz; a shot not in by then is kept out
env:
  reward_profile: sparse    # +1 kept out, -1 goal: what the targets count
learner:
  gamma: 1.0
  min_alpha: 0.05
  initial_q: 0.0            # ties go to stand_still: an untried action is not taken greedily
  epsilon_start: 0.15       # a random allowed action at this share of the decisions ...
  epsilon_end: 0.02         # ... falling linearly to this over 1200 shots
  epsilon_decay_episodes: 1200
