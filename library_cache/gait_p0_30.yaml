problem:
  speed_mps: 0.3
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
iterations: 246
solve_time_s: 73.90592568899956
dynamics_time_s: 39.261717790283
cost:
  total: 3566.29552218069
  torque: 3472.589216945449
  posture: 93.70630523524103
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7078907806888921e-06
    stance_foot_height_m: 4.608165117825358e-07
    rod_closure_m: 2.0008217305189646e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 2.753004677613635e-06
    pelvis_stance_distance_m: 2.0596424810115366e-07
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 9.925099749984352e-08
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.039047589978339e-08
    touchdown_foot_height_m: 6.836770018170402e-09
    impact_velocity_xy_mps: 5.516043628805978e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 3.005373727660299e-13
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 2.4071320492424775e-09
  worst_violation: 2.753004677613635e-06
  forward_simulation:
    pelvis_deviation_m: 4.083159943710654e-06
    swing_foot_deviation_m: 1.1257216306919146e-05
    forward_sim_deviation_m: 1.1257216306919146e-05
    integrator_steps: 157
  forward_sim_deviation_m: 1.1257216306919146e-05
  periodicity_residual: 1.5015382826000234e-08
problem_key: f39b72a94b70e340
