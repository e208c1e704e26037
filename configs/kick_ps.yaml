# robosoccer train kick_ps --config configs/kick_ps.yaml --out runs/kick_ps2_seed0 [--set seed=1]
# The keyframe kick, found by the cross-entropy method in Kick-v0's targets variant from the paper's
# set-up (ball on the centre spot, robot 0.153 m behind it and 0.049 m to its right), with 0.02 rad of
# start-pose noise and 1 cm of ball noise: four openings of 10 generations from the still leg, the best
# of them on validation searched on for 30 more at full power, then 12 for power 0.
seed: 0
population: 20
elite: 5
openings: 4
opening_generations: 10
generations_full: 30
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
