seed: 2010
eval_shots: 400
eval_chunk: 50
keepers:
- keeper_rules
- keeper_learned
baseline: keeper_rules
policy_files:
  keeper_learned: runs/keeper_learned_seed2530/keeper_learned.npz
perceptions:
- truth
- noisy
- camera
max_cycles: 240
env:
  action_mode: skill
  kick_controller: learned
  learned_kick: kick_ps
  shooter: launcher
  reward_profile: fossel2010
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
rules:
  impact_margin_m: 0.15
  min_speed_mps: 0.25
  act_distance_m: 2.0
  dive_time_s: 0.9
  hold_half_width_m: 0.12
  hold_time_s: 5.0
  penalty_box_depth_m: 0.6
  clear_reach_m: 0.3
  home_tolerance_m: 0.15
