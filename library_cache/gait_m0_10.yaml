problem:
  speed_mps: -0.1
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
iterations: 890
solve_time_s: 405.43609949200254
dynamics_time_s: 218.7343610828284
cost:
  total: 3564.846449347912
  torque: 3490.3730431959702
  posture: 74.47340615194162
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.476619908417521e-06
    stance_foot_height_m: 8.012143924013282e-07
    rod_closure_m: 1.0019542973083162e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 2.8511712698575664e-06
    pelvis_stance_distance_m: 1.3576484143573708e-06
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 1.8631738607049727e-07
    swing_clearance_m: 9.366839220925627e-09
    touchdown_foot_pitch_rad: 4.605442594201976e-13
    touchdown_foot_height_m: 1.3565953915772866e-12
    impact_velocity_xy_mps: 1.0672218312150693e-10
    impact_velocity_z_mps: 8.970875153835323e-09
    average_sagittal_velocity_mps: 4.3021142204224816e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 7.373879284955365e-12
  worst_violation: 2.8511712698575664e-06
  forward_simulation:
    pelvis_deviation_m: 9.909453649642905e-05
    swing_foot_deviation_m: 0.0006773837203907033
    forward_sim_deviation_m: 0.0006773837203907033
    integrator_steps: 199
  forward_sim_deviation_m: 0.0006773837203907033
  periodicity_residual: 4.0647013532790766e-10
problem_key: 112bffdb5d6f8b62
