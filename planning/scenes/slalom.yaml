# The gait-library paper's slalom: constant forward speed, lateral velocity a cosine of x with
# the pole spacing (planning.guidance, law "slalom"), the pole row fitted to the poles detected
# in slalom.png. Regenerate the image with `python tools/make_run_scenes.py`.
#
# Guidance tuning (the walking controller is not tuned here): 0.6 m/s is the slowest forward
# speed the shipped library walks steadily (0.1 to 0.4 m/s fell within 7 s when this scene was
# made); the controller walks about 2 to 3 times the commanded lateral speed, a second or so
# late, hence the feed-forward scale 0.4 on the paper's cosine and the lateral feedback.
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
speed_mps: 0.6
timeout_s: 40.0
goal_tolerance_m: 0.3
guidance:
  law: slalom
  min_forward_speed_mps: 0.6
  max_lateral_speed_mps: 0.15
  feedforward_scale: 0.4
  lateral_gain_per_s: 0.3
  correction_gain_m4_per_s: 0.002
  correction_influence_m: 0.2
  amplitude_m: 0.5
  first_side: left
