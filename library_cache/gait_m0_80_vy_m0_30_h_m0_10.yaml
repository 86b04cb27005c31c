problem:
  speed_mps: -0.8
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
iterations: 39
solve_time_s: 21.0246702450022
dynamics_time_s: 6.573575157985033
cost:
  total: 4483.531795424351
  torque: 4300.029623702461
  posture: 183.5021717218899
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.9401174816701126e-06
    stance_foot_height_m: 2.3871697433577865e-06
    rod_closure_m: 1.662010529202007e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0667402505818971e-05
    average_torso_yaw_rad: 4.116147195613526e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.717018838863373e-13
    touchdown_foot_height_m: 9.039158310741868e-13
    impact_velocity_xy_mps: 5.10702591327572e-15
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.1760371282653068e-14
  worst_violation: 1.0667402505818971e-05
  forward_simulation:
    pelvis_deviation_m: 1.126775494191823e-05
    swing_foot_deviation_m: 0.00011042071272672588
    forward_sim_deviation_m: 0.00011042071272672588
    integrator_steps: 100
  forward_sim_deviation_m: 0.00011042071272672588
  periodicity_residual: 1.355981265049877e-06
  dynamics_residual_N: 0.38375173369473714
  pair:
    periodicity_a_to_b: 2.1980017139711094e-08
    periodicity_b_to_a: 1.355981265049877e-06
    average_sagittal_velocity_mps: -0.7999999999999999
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_p0_30_h_m0_10
step_cost:
  total: 4527.012090188627
  torque: 4343.770751562492
  posture: 183.24133862613488
problem_key: bc259eee32cf019f
