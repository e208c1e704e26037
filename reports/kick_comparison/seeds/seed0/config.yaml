trials: 100
seed: 0
pose_noise_rad: 0.02
ball_noise_m: 0.01
hold_s: 0.5
learned_kick: runs/kick_ps2_seed0/kick_ps.npz
powers:
- 0.0
- 0.25
- 0.5
- 0.75
power_trials: 20
