seed: 0
phases: 12
first_role: keeper
duels_per_phase: 200
batch_duels: 20
latest_share: 0.5
opponent_weighting: uniform
eval_duels: 20
eval_seed: 100000
final_eval_duels: 1000
validation_duels: 40
validation_seed: 200000
best_rule: every_opponent
elo_k: 16.0
initial_rating: 1000.0
baseline_strikers:
- striker_scripted
baseline_keepers:
- keeper_rules
max_cycles: 600
striker:
  learner: striker_q
  init: null
  q:
    aims:
    - -0.85
    - -0.6
    - -0.3
    - 0.0
    - 0.3
    - 0.6
    - 0.85
    powers:
    - 0.7
    - 1.0
    distance_edges_m:
    - 1.0
    - 2.0
    ball_y_edges_m:
    - -0.3
    - 0.3
    keeper_edges_m:
    - -0.08
    - -0.03
    - 0.03
    - 0.08
    alpha: 0.1
    selection: epsilon_greedy
    epsilon: 0.2
    tau: 0.2
keeper:
  learner: keeper_learned
  init: shipped
  q:
    alpha: 0.1
    gamma: 0.5
    alpha_schedule: constant
    selection: softmax
    epsilon: 0.1
    tau: 0.5
    hold_until_state_changes: true
    state:
      field_depth_edges_m:
      - 0.4
      - 0.8
      - 1.2
      field_lateral_edges_m:
      - -0.4
      - 0.4
      speed_edges_mps:
      - 0.3
      - 0.9
      - 1.4
      impact_edges_m:
      - -0.9
      - -0.35
      - -0.12
      - 0.12
      - 0.35
      - 0.9
  dqn:
    hidden:
    - 64
    - 64
    gamma: 0.98
    n_step: 8
    learning_rate: 0.001
    batch_size: 64
    replay_capacity: 20000
    learn_starts: 200
    updates_per_decision: 4
    target_sync_updates: 250
    epsilon_start: 0.5
    epsilon_end: 0.02
    epsilon_decay_episodes: 400
    reward_scale: 0.01
  learned:
    gamma: 1.0
    initial_q: 0.5
    actions:
    - stand_still
    - strafe_left
    - strafe_right
    - dive_left
    - dive_right
    - stand_up
    min_alpha: 0.1
    explore_wait_share: 0.5
    explore_wait_max_s: 1.5
    epsilon_start: 0.05
    epsilon_end: 0.01
    epsilon_decay_episodes: 1200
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
      fit_weights: equal
  learned_step: null
env:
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
