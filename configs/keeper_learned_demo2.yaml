# robosoccer train keeper_learned --config configs/keeper_learned_demo2.yaml --out runs/keeper_learned_demo2
# configs/keeper_learned_demo.yaml with a better demonstrator and fit: the line through the sightings
# weighted by range (fit_weights: range) and keeper_rules diving at 1.0 s instead of 0.9, and 1500
# demonstrations of 3000 episodes. Why: under noisy perception keeper_rules reading that fit keeps out
# 220 of the 310 on-target evaluation shots (27 / 12 against the rules alone, McNemar p = 0.024), where
# the demonstrator of keeper_learned_demo.yaml kept out 216 and the keeper trained from it 209
# (python scripts/rules_fit_probe.py --perception noisy --weights range --set dive_time_s=1.0; docs/keeper.md).
episodes: 3000
seed: 2520
shot_seed: 2521
perceptions: [truth, noisy]
checkpoint_every: 50
validation_shots: 100       # per perception, greedy, on target counted (50 picked a lucky checkpoint)
validation_every: 500
validation_shot_seed: 2522
max_cycles: 240             # 4 s per shot at 60 Hz; a shot not in by then is kept out
duel_every: 4               # every 4th training episode is a duel (the env's sparse reward), strikers in turn
duel_strikers: [striker_scripted, rspso_striker]
duel_max_cycles: 600        # 10 s at 60 Hz
validation_duels: 10        # per striker, seeds 2523.., greedy; their save rate is a third of the validation mean
demonstrations: 1500        # episodes 0-1499, drills and duels alike
demonstrator:
  dive_time_s: 1.0          # keeper_rules' other thresholds as configured by default
env:
  reward_profile: sparse    # +1 kept out, -1 goal: what the targets count
learner:
  actions: [stand_still, strafe_left, strafe_right, dive_left, dive_right, stand_up]
  gamma: 1.0
  min_alpha: 0.03           # never average over all targets (they change as it learns), but over ~30: a value
                            # of +-1 outcomes keeps a spread of up to 0.12 (sd) at 0.03, 0.23 at 0.1
  initial_q: 0.5            # optimistic, ties to stand_still: every skill gets tried where waiting failed
  explore_wait_share: 0.5   # exploring starts: half the shots stand still up to a random moment ...
  explore_wait_max_s: 1.5   # ... uniform in [0, 1.5] s
  epsilon_start: 0.05       # a random allowed action at this share of the decisions ...
  epsilon_end: 0.01         # ... falling linearly to this over 3000 episodes
  epsilon_decay_episodes: 3000
  state:
    impact_edges_m: [0.1, 0.2, 0.32, 0.46, 0.62, 0.8]   # |impact - keeper y|, + a bucket for no estimate
    time_edges_s: [0.3, 0.55, 0.8, 1.1, 1.5, 2.0]        # to the keeper's line, + a bucket for stops first
    track: fitted           # the path fitted over its last second of sightings, not the env's two-sighting one
    fit_window_s: 1.0
    fit_speed_window_s: 0.4
    fit_weights: range      # 1 / (0.1 m + range)^2: near sightings are the precise ones
