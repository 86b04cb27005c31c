problem:
  speed_mps: -0.6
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
iterations: 120
solve_time_s: 40.58434801900148
dynamics_time_s: 19.584110108760797
cost:
  total: 3815.5939086922335
  torque: 3685.7431461850147
  posture: 129.8507625072191
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 5.120465382632555e-06
    stance_foot_height_m: 1.6317315960842627e-06
    rod_closure_m: 2.6362635408005985e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 2.1327357423467364e-05
    pelvis_stance_distance_m: 1.0125856153564428e-08
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 4.933340324686335e-08
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.5383293110606917e-10
    touchdown_foot_height_m: 1.1257642734685547e-10
    impact_velocity_xy_mps: 4.3237575464427636e-09
    impact_velocity_z_mps: 6.2070653061852e-09
    average_sagittal_velocity_mps: 2.4424906541753444e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 8.720928423855412e-10
  worst_violation: 2.1327357423467364e-05
  forward_simulation:
    pelvis_deviation_m: 0.00022097149629540658
    swing_foot_deviation_m: 0.0007494587024429278
    forward_sim_deviation_m: 0.0007494587024429278
    integrator_steps: 205
  forward_sim_deviation_m: 0.0007494587024429278
  periodicity_residual: 5.861787388816708e-09
problem_key: 673a5a72ad6a9365
