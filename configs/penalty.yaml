# The penalty duel env's settings (robosoccer.config.PenaltyEnvConfig), here at their defaults.
# Use with: penalty_v0.parallel_env(config=load_yaml("configs/penalty.yaml", PenaltyEnvConfig)), or as the
# env: section of configs/match.yaml and configs/shootout.yaml.
control_hz: 60        # agent decisions per second; must divide the 240 Hz physics rate
kick_controller: learned   # the striker's kick in skill mode: learned (learned_kick) or scripted (kick_left)
learned_kick: kick_ps      # a policy in policies/ (kick_ps, or Claes 2009's kick_q) or a path to its .npz
max_cycles: 900       # control steps before a timeout (15 s at 60 Hz)
start:                # uniform ranges [low, high], drawn at every reset from the env's Generator
  ball_x_m: {low: -0.02, high: 0.02}          # ball offset from the penalty mark, along the field
  ball_y_m: {low: -0.02, high: 0.02}          # ... and across it
  striker_behind_m: {low: 0.16, high: 0.175}  # striker torso behind the ball
  striker_ball_left_m: {low: 0.045, high: 0.055}  # ball this far to the striker's left (its kicking foot)
  striker_yaw_rad: {low: -0.05, high: 0.05}   # heading error from facing the goal
  keeper_forward_m: {low: 0.12, high: 0.15}   # keeper torso in front of its goal line
  keeper_y_m: {low: -0.15, high: 0.15}
  keeper_yaw_rad: {low: -0.05, high: 0.05}
referee:
  moving_speed_mps: 0.10  # the ball counts as played once it moved this fast
  stop_speed_mps: 0.03    # a played ball slower than this ...
  stop_time_s: 0.5        # ... for this long has stopped (short, or save if the keeper touched it)
render:
  width_px: 320
  height_px: 240
