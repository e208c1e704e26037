episodes: 3000
seed: 2520
shot_seed: 2521
perceptions:
- truth
- noisy
checkpoint_every: 50
validation_shots: 100
validation_every: 500
validation_shot_seed: 2522
max_cycles: 240
env:
  action_mode: skill
  kick_controller: learned
  learned_kick: kick_ps
  shooter: launcher
  reward_profile: sparse
  perception:
    mode: truth
    sample_hz: 30
    track_baseline_s: 0.2
    noisy:
      distance_noise_base_m: 0.02
      distance_noise_fraction: 0.05
      angle_noise_deg: 2.0
      drop_base: 0.05
      drop_per_m: 0.05
      drop_max: 0.5
      max_range_m: 6.0
    camera:
      width_px: 160
      height_px: 120
  shots:
    start_x_m:
      low: -0.2
      high: 0.2
    start_y_m:
      low: -0.3
      high: 0.3
    target_y_m:
      low: -0.95
      high: 0.95
    speed_mps:
      low: 0.8
      high: 1.8
  control_hz: 60
  max_cycles: 900
  start:
    ball_x_m:
      low: -0.02
      high: 0.02
    ball_y_m:
      low: -0.02
      high: 0.02
    striker_behind_m:
      low: 0.16
      high: 0.175
    striker_ball_left_m:
      low: 0.045
      high: 0.055
    striker_yaw_rad:
      low: -0.05
      high: 0.05
    keeper_forward_m:
      low: 0.12
      high: 0.15
    keeper_y_m:
      low: -0.15
      high: 0.15
    keeper_yaw_rad:
      low: -0.05
      high: 0.05
  referee:
    moving_speed_mps: 0.1
    stop_speed_mps: 0.03
    stop_time_s: 0.5
    decide_early: true
    watch_early: false
    early_line_margin_m: 0.1
    early_post_margin_m: 0.05
    early_robot_margin_m: 0.3
    early_reach_speed_mps: 1.5
    early_reach_cap_m: 1.0
    early_slip_mps: 0.05
  physics:
    carpet_deceleration_mps2: 0.35
    ball_carpet_friction: 0.6
    ball_spinning_friction: 0.0008
    ball_carpet_restitution: 0.3
    ball_robot_restitution: 0.45
    ball_goal_restitution: 0.5
    link_damping: 0.0
  render:
    width_px: 320
    height_px: 240
learner:
  gamma: 1.0
  initial_q: 0.5
  actions:
  - stand_still
  - strafe_left
  - strafe_right
  - dive_left
  - dive_right
  - stand_up
  min_alpha: 0.03
  explore_wait_share: 0.5
  explore_wait_max_s: 1.5
  epsilon_start: 0.05
  epsilon_end: 0.01
  epsilon_decay_episodes: 3000
  state:
    impact_edges_m:
    - 0.1
    - 0.2
    - 0.32
    - 0.46
    - 0.62
    - 0.8
    time_edges_s:
    - 0.3
    - 0.55
    - 0.8
    - 1.1
    - 1.5
    - 2.0
    deceleration_mps2: 0.35
    track: fitted
    fit_window_s: 1.0
    fit_speed_window_s: 0.4
    fit_weights: range
duel_every: 4
duel_strikers:
- striker_scripted
- rspso_striker
duel_env:
  action_mode: skill
  kick_controller: learned
  learned_kick: kick_ps
  shooter: striker
  reward_profile: sparse
  perception:
    mode: truth
    sample_hz: 30
    track_baseline_s: 0.2
    noisy:
      distance_noise_base_m: 0.02
      distance_noise_fraction: 0.05
      angle_noise_deg: 2.0
      drop_base: 0.05
      drop_per_m: 0.05
      drop_max: 0.5
      max_range_m: 6.0
    camera:
      width_px: 160
      height_px: 120
  shots:
    start_x_m:
      low: -0.2
      high: 0.2
    start_y_m:
      low: -0.3
      high: 0.3
    target_y_m:
      low: -0.95
      high: 0.95
    speed_mps:
      low: 0.8
      high: 1.8
  control_hz: 60
  max_cycles: 900
  start:
    ball_x_m:
      low: -0.02
      high: 0.02
    ball_y_m:
      low: -0.02
      high: 0.02
    striker_behind_m:
      low: 0.16
      high: 0.175
    striker_ball_left_m:
      low: 0.045
      high: 0.055
    striker_yaw_rad:
      low: -0.05
      high: 0.05
    keeper_forward_m:
      low: 0.12
      high: 0.15
    keeper_y_m:
      low: -0.15
      high: 0.15
    keeper_yaw_rad:
      low: -0.05
      high: 0.05
  referee:
    moving_speed_mps: 0.1
    stop_speed_mps: 0.03
    stop_time_s: 0.5
    decide_early: true
    watch_early: false
    early_line_margin_m: 0.1
    early_post_margin_m: 0.05
    early_robot_margin_m: 0.3
    early_reach_speed_mps: 1.5
    early_reach_cap_m: 1.0
    early_slip_mps: 0.05
  physics:
    carpet_deceleration_mps2: 0.35
    ball_carpet_friction: 0.6
    ball_spinning_friction: 0.0008
    ball_carpet_restitution: 0.3
    ball_robot_restitution: 0.45
    ball_goal_restitution: 0.5
    link_damping: 0.0
  render:
    width_px: 320
    height_px: 240
duel_max_cycles: 600
validation_duels: 10
validation_duel_seed: 2523
demonstrations: 1500
demonstrator:
  impact_margin_m: 0.15
  min_speed_mps: 0.25
  act_distance_m: 2.0
  dive_time_s: 1.0
  hold_half_width_m: 0.12
  hold_time_s: 5.0
  penalty_box_depth_m: 0.6
  clear_reach_m: 0.3
  home_tolerance_m: 0.15
