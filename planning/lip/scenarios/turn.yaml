# Turning left by 90 degrees: six steps of 15 degrees heading increment each.
name: turn
description: >-
  Walk 0.25 m steps while turning left by 6 x 15 = 90 degrees, then stop with the feet together.
pendulum:
  com_height_m: 0.85
  support_time_s: 0.4
initial:
  first_support: right
  support_foot_xy_m: [0.0, 0.0]
  heading_deg: 0.0
  ground_height_m: 0.0
  com_start: walk_primitive
steps:
  sx_m:        [0.0, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.0]
  sy_m:        [0.2, 0.2,  0.2,  0.2,  0.2,  0.2,  0.2,  0.2,  0.2]
  s_theta_deg: [0.0, 15.0, 15.0, 15.0, 15.0, 15.0, 15.0, 0.0,  0.0]
foot_placement:
  weight_position: 10.0
  weight_velocity: 1.0
swing:
  clearance_m: 0.15
limits:
  max_leg_length_m: 1.0
