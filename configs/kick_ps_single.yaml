# robosoccer train kick_ps --config configs/kick_ps_single.yaml --out runs/kick_ps_seed1 --set seed=1
# The search without openings: one cross-entropy search from the still leg, 40 generations at full
# power, then 12 for power 0. The shipped kick (policies/kick_ps.npz, seed 1) was made with it; the
# five seeds of docs/kick.md too. configs/kick_ps.yaml adds the openings.
seed: 0
population: 20
elite: 5
generations_full: 40
generations_power: 12
episodes_per_candidate: 2
powers: [0.3, 0.65]
validation_episodes: 10
env:
  ball_spot: centre
  actions: targets
  pose_noise_rad: 0.02
  ball_noise_m: 0.01
  decision_hz: 30
  learner_steps: 45
