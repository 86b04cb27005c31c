# The gait-library paper's slalom: constant forward speed, lateral velocity a cosine of x with
# the pole spacing (planning.navigation.guidance, law "slalom"), the pole row fitted to the poles detected
# in slalom.png. Regenerate the image with `python tools/make_run_scenes.py`.
#
# Guidance: the tracking gains are planning.navigation.guidance's defaults (feed-forward scale 1 on the
# paper's cosine, lateral feedback 0.5 /s, lateral clip 0.15 m/s) with a 1 s preview (0.4 m)
# for the walk's lag and an amplitude of 0.6 m (0.25 m of nominal clearance). 0.4 m/s is well
# inside the range the controller walks (-1 to 1 m/s). It reaches the goal in about 30 s,
# clearance about 0.16 m. (With the earlier controller, whose lateral speed ran 1.5 to 2 times
# the command, this scene needed a feed-forward scale of 0.5, feedback 0.15 /s and a 0.12 m/s
# clip; on the current controller those leave 5 mm of clearance.) Within 1 m of the goal's x
# the forward speed falls off, and past it the robot walks back (down to -0.25 m/s) towards
# the goal instead of walking on.
description: slalom through a row of three poles (the gait-library paper's cosine law)
start: [0.0, 0.0]
goal: [12.0, 0.0]
bounds: {x_min: -1.0, x_max: 13.0, y_min: -1.5, y_max: 1.5}
robot_radius_m: 0.25
image:
  file: slalom.png
  metres_per_pixel: 0.015
  origin_m: [-1.0, -1.5]
obstacles:  # ground truth: scoring and the image generator only, never planning
  - [2.0, 0.0, 0.1]
  - [6.0, 0.0, 0.1]
  - [10.0, 0.0, 0.1]
speed_mps: 0.4
timeout_s: 40.0
goal_tolerance_m: 0.3
guidance:
  law: slalom
  min_forward_speed_mps: -0.25
  max_lateral_speed_mps: 0.15
  slow_down_radius_m: 1.0
  feedforward_scale: 1.0
  lateral_gain_per_s: 0.5
  preview_s: 1.0
  correction_gain_m4_per_s: 0.002
  correction_influence_m: 0.2
  amplitude_m: 0.6
  first_side: left
