problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.3
  step_height_m: -0.1
  step_time_s: 0.4
  num_knots: 18
  refined_end_intervals: 2
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  foot_distance_margin_m: 0.0001
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
  lift_off_pitch_rate: true
  swing_pitch_rate: false
  stance_width_m: 0.27
  solver:
    name: ipopt
    hessian: exact
    compiled: true
    exact_mu_init: 0.0001
    cold_start: touchdown_first
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 13
solve_time_s: 8.776757582003484
dynamics_time_s: 2.320157635003852
cost:
  total: 4562.426726806178
  torque: 4392.524251878316
  posture: 169.90247492786133
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.3328156729406366e-06
    stance_foot_height_m: 1.2652858257453103e-06
    rod_closure_m: 1.4174839080283164e-10
    friction_cone_N: 7.355727646368514e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.027441306334823e-05
    average_torso_yaw_rad: 3.6174315274424985e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.432871995983783e-11
    touchdown_foot_height_m: 3.543734750088845e-12
    impact_velocity_xy_mps: 8.331160761265721e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.3221424783059774e-12
  worst_violation: 1.027441306334823e-05
  forward_simulation:
    pelvis_deviation_m: 8.338775711389129e-06
    swing_foot_deviation_m: 4.634577996383441e-05
    forward_sim_deviation_m: 4.634577996383441e-05
    integrator_steps: 102
  forward_sim_deviation_m: 4.634577996383441e-05
  periodicity_residual: 3.6477247888910824e-08
  dynamics_residual_N: 0.4284633854896356
  pair:
    periodicity_a_to_b: 3.6477247888910824e-08
    periodicity_b_to_a: 2.005696786433475e-08
    average_sagittal_velocity_mps: 0.6000000000000009
    average_lateral_velocity_mps: -0.29999999999999766
    average_sagittal_velocity_error_mps: 8.881784197001252e-16
    average_lateral_velocity_error_mps: 2.3314683517128287e-15
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_30_h_m0_10
step_cost:
  total: 4649.068838291885
  torque: 4470.359010901344
  posture: 178.70982739054136
problem_key: a8006afdd745d5dd
