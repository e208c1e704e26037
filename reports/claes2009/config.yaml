seed: 2009
runs: 3
episodes: 400
algorithms:
- q_learning
- sarsa
selections:
- epsilon_soft
- epsilon_greedy
- softmax
alphas:
- 0.9
- 0.5
gammas:
- 0.9
- 0.5
schedules:
- decreasing
- constant
moving_average: 30
warmup_band: 0.1
confidence: 0.9
checkpoint_every: 50
env:
  ball_spot: centre
  robot_behind_m: 0.153
  robot_right_m: 0.049
  robot_yaw_offset_deg: 0.0
  balance_keyframes: 2
  buckets: 10
  decision_hz: 30
  learner_steps: 45
  hold_s: 0.5
  roll_max_s: 8.0
  pose_noise_rad: 0.0
  ball_noise_m: 0.0
  actions: moves
  fall_tilt_deg: 45.0
  reward_profile: claes2009
  reward:
    zmp_inside_scale: 5.0
    zmp_outside_penalty: -25.0
    unsupported_penalty: -5.0
    fall_penalty: -500.0
    speed_weight: 250.0
    goal_bonus: 1000.0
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
learner:
  algorithm: q_learning
  selection: softmax
  alpha: 0.9
  gamma: 0.9
  alpha_schedule: constant
  epsilon: 0.1
  epsilon_decay: 0.005
  tau: 1.0
  use_action_mask: true
