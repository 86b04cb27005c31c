problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.1
  step_height_m: 0.0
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
iterations: 17
solve_time_s: 13.151469928001461
dynamics_time_s: 3.900270179998188
cost:
  total: 3732.110963396074
  torque: 3666.3572983235094
  posture: 65.75366507256471
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3855690078196092e-06
    stance_foot_height_m: 2.5961955871928177e-07
    rod_closure_m: 1.2093726020623308e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.291632566370035e-06
    average_torso_yaw_rad: 2.645377066187016e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.7952155273300985e-11
    touchdown_foot_height_m: 1.6409096303959814e-12
    impact_velocity_xy_mps: 1.0705880626460385e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.216449660063518e-14
  worst_violation: 8.291632566370035e-06
  forward_simulation:
    pelvis_deviation_m: 1.075036459677587e-05
    swing_foot_deviation_m: 8.217491999060224e-05
    forward_sim_deviation_m: 8.217491999060224e-05
    integrator_steps: 99
  forward_sim_deviation_m: 8.217491999060224e-05
  periodicity_residual: 1.8160142112311206e-08
  dynamics_residual_N: 0.19266399572178372
  pair:
    periodicity_a_to_b: 1.8160142112311206e-08
    periodicity_b_to_a: 1.7038441157968265e-08
    average_sagittal_velocity_mps: -0.2000000000000001
    average_lateral_velocity_mps: 0.10000000000000026
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 2.498001805406602e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_20_vy_m0_10
step_cost:
  total: 3742.8142975294995
  torque: 3677.554198923994
  posture: 65.2600986055056
problem_key: a06d48a894f715c6
