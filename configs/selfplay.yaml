# robosoccer selfplay --config configs/selfplay.yaml [--workers 2 | --ray local|auto|HOST:PORT]
# Alternating self-play (robosoccer.config.SelfPlayConfig): phase 0 trains the keeper, phase 1 the striker, ...
seed: 0
phases: 8
first_role: keeper
duels_per_phase: 200
batch_duels: 20          # the learner is frozen within a batch; a checkpoint after each
latest_share: 0.5        # share of a phase's duels against the newest opponent checkpoint
opponent_weighting: uniform  # or pfsp: tried, no better for the keeper (docs/selfplay.md)
eval_duels: 20           # greedy duels of a new member against each member of the other role
eval_seed: 100000
final_eval_duels: 1000   # at the end: each role's best, its start and the baselines, every pairing (about 55 min on 2 workers; 200 could not tell keeper-3 from keeper-0)
validation_duels: 40     # each checkpoint against the other role's baselines and start; the best is kept
elo_k: 16
initial_rating: 1000
baseline_strikers: [striker_scripted]
baseline_keepers: [keeper_rules]
max_cycles: 600          # 10 s at 60 Hz
striker:
  learner: striker_q     # a menu of (aim, power) set-ups, bucketed ball and keeper positions
  q:
    alpha: 0.1
    selection: epsilon_greedy
    epsilon: 0.2
keeper:
  learner: keeper_q      # or keeper_dqn (torch), or keeper_learned (needs env.reward_profile: sparse)
  init: shipped          # start from policies/keeper_q.npz (trained on launched shots); null: untrained
  q:
    alpha: 0.1           # fine-tuning: a fifth of the step the shipped table was trained with
    gamma: 0.5
    selection: softmax
    tau: 0.5
env:
  perception:
    mode: truth
