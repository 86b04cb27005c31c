problem:
  speed_mps: 0.0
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
    print_level: 0
status: solved
solver: ipopt
solver_status: Algorithm stopped at a point that was converged, not to "desired" tolerances,
  but to "acceptable" tolerances (see the acceptable-... options). (IPOPT status 1)
iterations: 474
solve_time_s: 310.3104911039991
dynamics_time_s: 161.8775136748718
cost:
  total: 3534.86268331303
  torque: 3460.7948482806405
  posture: 74.06783503238954
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.1137963911742617e-06
    stance_foot_height_m: 8.845732347925739e-07
    rod_closure_m: 2.9876423557340104e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 7.985223676731934e-09
    pelvis_stance_distance_m: 1.2593407079375396e-06
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 1.8290885416216924e-07
    swing_clearance_m: 3.89489393515241e-09
    touchdown_foot_pitch_rad: 4.4618447668046655e-11
    touchdown_foot_height_m: 7.124679318737392e-11
    impact_velocity_xy_mps: 2.379081445735842e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.235191198796116e-14
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.0827538865498809e-10
  worst_violation: 3.1137963911742617e-06
  forward_simulation:
    pelvis_deviation_m: 1.889193920248876e-05
    swing_foot_deviation_m: 0.0001672578859078807
    forward_sim_deviation_m: 0.0001672578859078807
    integrator_steps: 185
  forward_sim_deviation_m: 0.0001672578859078807
  periodicity_residual: 1.0360486912830424e-09
problem_key: 823aa8897aa18725
