problem:
  speed_mps: 0.8
  step_time_s: 0.4
  num_knots: 16
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  stance_width_m: 0.27
  solver:
    name: ipopt
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
status: solved
solver: ipopt
solver_status: Algorithm stopped at a point that was converged, not to "desired" tolerances,
  but to "acceptable" tolerances (see the acceptable-... options). (IPOPT status 1)
iterations: 491
solve_time_s: 166.72641120900153
dynamics_time_s: 83.61395947566052
cost:
  total: 3798.823432131236
  torque: 3674.9901834641037
  posture: 123.83324866713225
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.4220317563772298e-06
    stance_foot_height_m: 1.823748990568974e-06
    rod_closure_m: 2.5144275550559314e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 8.009927628743752e-05
    pelvis_stance_distance_m: 9.993257554796742e-09
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 4.0355814079568245e-07
    swing_clearance_m: 9.76863204216194e-09
    touchdown_foot_pitch_rad: 2.495675655963113e-13
    touchdown_foot_height_m: 8.918907279387156e-13
    impact_velocity_xy_mps: 2.19087738402568e-11
    impact_velocity_z_mps: 9.155040725516983e-09
    average_sagittal_velocity_mps: 2.220446049250313e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 2.376765451117535e-12
  worst_violation: 8.009927628743752e-05
  forward_simulation:
    pelvis_deviation_m: 2.847233270840682e-05
    swing_foot_deviation_m: 0.0003794934880892259
    forward_sim_deviation_m: 0.0003794934880892259
    integrator_steps: 182
  forward_sim_deviation_m: 0.0003794934880892259
  periodicity_residual: 1.3073098159566143e-11
problem_key: c867f99d4dcb466a
