# An obstacle field: the APF planner (with its local-minimum escape) plans around the obstacles
# detected in obstacle_field.png, and the walk tracks that plan at a constant forward speed
# (planning.navigation.guidance, law "apf_plan"). Regenerate the image with
# `python tools/make_run_scenes.py`.
#
# Guidance: the slalom's tracking gains (see slalom.yaml) at 0.3 m/s; the preview reads the
# plan 1 s (0.3 m) ahead. It reaches the goal in about 40 s, clearance about 0.14 m. (At 0.4
# m/s, on the earlier controller, the plan's steeper turns between the obstacles held the
# lateral command at its clip for seconds and the sway it excited ended in a fall at 17.9 s.)
# The reactive law (law: apf, with repulsive_gain_m4_per_s 0.1 and no tracking keys) was not
# re-run on the current controller.
description: an obstacle field, crossed along the APF plan around the detected obstacles
start: [0.0, 0.0]
goal: [12.0, 0.0]
bounds: {x_min: -1.0, x_max: 13.0, y_min: -2.0, y_max: 2.0}
robot_radius_m: 0.25
image:
  file: obstacle_field.png
  metres_per_pixel: 0.015
  origin_m: [-1.0, -2.0]
obstacles:  # ground truth: scoring and the image generator only, never planning
  - [3.0, 0.2, 0.3]
  - [3.6, -1.4, 0.25]
  - [6.5, -0.5, 0.3]
  - [7.0, 1.3, 0.25]
  - [9.5, 0.3, 0.3]
  - [10.0, -1.5, 0.2]
speed_mps: 0.3
timeout_s: 50.0
goal_tolerance_m: 0.3
guidance:
  law: apf_plan
  min_forward_speed_mps: -0.25
  max_lateral_speed_mps: 0.15
  slow_down_radius_m: 1.0
  apf:
    attractive_switch_distance_m: 1.0
    repulsive_gain_m4_per_s: 0.1
    repulsive_influence_m: 1.0
  feedforward_scale: 1.0
  lateral_gain_per_s: 0.5
  preview_s: 1.0
  correction_gain_m4_per_s: 0.002
  correction_influence_m: 0.2
