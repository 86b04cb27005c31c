problem:
  speed_mps: 0.5
  lateral_speed_mps: 0.3
  step_height_m: 0.1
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
iterations: 9
solve_time_s: 2.8555500689981272
dynamics_time_s: 0.8203006189869484
cost:
  total: 4790.376736734518
  torque: 4637.526897097279
  posture: 152.8498396372388
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 5.919490357914059e-06
    stance_foot_height_m: 1.6190834367241225e-06
    rod_closure_m: 2.4890145500222616e-10
    friction_cone_N: 1.710614335284752e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4065113661833887e-05
    average_torso_yaw_rad: 3.9221742248549823e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.909767645402399e-11
    touchdown_foot_height_m: 3.847636098619489e-11
    impact_velocity_xy_mps: 4.1670222827860925e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.562350497394618e-12
  worst_violation: 1.4065113661833887e-05
  forward_simulation:
    pelvis_deviation_m: 1.3671253569465154e-05
    swing_foot_deviation_m: 0.00019574259126880876
    forward_sim_deviation_m: 0.00019574259126880876
    integrator_steps: 101
  forward_sim_deviation_m: 0.00019574259126880876
  periodicity_residual: 2.0334702366398005e-08
  dynamics_residual_N: 0.380487395309153
  pair:
    periodicity_a_to_b: 1.5598998981403156e-08
    periodicity_b_to_a: 2.0334702366398005e-08
    average_sagittal_velocity_mps: 0.4999999999999676
    average_lateral_velocity_mps: 0.30000000000000815
    average_sagittal_velocity_error_mps: 3.241851231905457e-14
    average_lateral_velocity_error_mps: 8.1601392309949e-15
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_m0_30_h_p0_10
step_cost:
  total: 4866.820354457892
  torque: 4716.137481512734
  posture: 150.68287294515815
problem_key: 6ed3a7522a8ac475
