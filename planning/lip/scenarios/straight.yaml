# Straight walking with the paper's step-parameter table (section 3.3).
name: straight
description: >-
  The paper's table (sx = 0, 0.3, 0.3, 0.3, 0 m; sy = 0.2 m) on flat ground, Cassie defaults.
pendulum:
  com_height_m: 0.85
  support_time_s: 0.4
initial:
  first_support: right            # the paper's assumption: footstep 0 is the right foot
  support_foot_xy_m: [0.0, 0.0]
  heading_deg: 0.0
  ground_height_m: 0.0
  com_start: walk_primitive       # CoM starts on the phase-0 walk primitive (steady entry)
steps:
  sx_m: [0.0, 0.3, 0.3, 0.3, 0.0]
  sy_m: [0.2, 0.2, 0.2, 0.2, 0.2]
foot_placement:
  weight_position: 10.0
  weight_velocity: 1.0
swing:
  clearance_m: 0.15
limits:
  max_leg_length_m: 1.0
