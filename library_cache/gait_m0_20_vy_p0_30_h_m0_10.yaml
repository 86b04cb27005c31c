problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.3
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
iterations: 9
solve_time_s: 7.009992736995628
dynamics_time_s: 1.924708741986251
cost:
  total: 4538.965524136591
  torque: 4423.744669929012
  posture: 115.22085420757885
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.2457621884214296e-06
    stance_foot_height_m: 1.3912570451385387e-06
    rod_closure_m: 1.1825518342334362e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.927214481530742e-06
    average_torso_yaw_rad: 3.32322519845218e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.3780777321954067e-10
    touchdown_foot_height_m: 2.080668970450006e-11
    impact_velocity_xy_mps: 3.009437143930427e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1814993428060916e-12
  worst_violation: 6.927214481530742e-06
  forward_simulation:
    pelvis_deviation_m: 8.12374340252107e-06
    swing_foot_deviation_m: 8.898924874261022e-05
    forward_sim_deviation_m: 8.898924874261022e-05
    integrator_steps: 99
  forward_sim_deviation_m: 8.898924874261022e-05
  periodicity_residual: 1.6712527667328558e-08
  dynamics_residual_N: 0.152246118465456
  pair:
    periodicity_a_to_b: 1.5031799527331913e-08
    periodicity_b_to_a: 1.6712527667328558e-08
    average_sagittal_velocity_mps: -0.20000000000000082
    average_lateral_velocity_mps: 0.3000000000000001
    average_sagittal_velocity_error_mps: 8.049116928532385e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_30_h_m0_10
step_cost:
  total: 4384.519184033968
  torque: 4273.257905011747
  posture: 111.26127902222052
problem_key: 9ebeb325cbba4a04
