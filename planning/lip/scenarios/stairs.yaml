# Stairs: three 0.12 m risers up (one footstep per tread), a step on the top landing,
# three risers down, then the feet together. Ground heights are per footstep, world frame.
name: stairs
description: >-
  Up three 0.12 m steps, across the 0.36 m landing and down three steps, 0.3 m treads.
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
  sx_m:            [0.0, 0.3,  0.3,  0.3,  0.3,  0.3,  0.3,  0.3, 0.0]
  sy_m:            [0.2, 0.2,  0.2,  0.2,  0.2,  0.2,  0.2,  0.2, 0.2]
  ground_height_m: [0.0, 0.12, 0.24, 0.36, 0.36, 0.24, 0.12, 0.0, 0.0]
foot_placement:
  weight_position: 10.0
  weight_velocity: 1.0
swing:
  clearance_m: 0.15
limits:
  max_leg_length_m: 1.0
