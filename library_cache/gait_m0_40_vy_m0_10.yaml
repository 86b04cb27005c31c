problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.1
  step_height_m: 0.0
  step_time_s: 0.4
  num_knots: 11
  refined_end_intervals: 2
  collocation: lobatto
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
    cold_start: auto
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    banded_stage_mu_init: 1.0e-07
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 19
solve_time_s: 10.492609461005486
dynamics_time_s: 2.185724000999471
cost:
  total: 3698.286693239991
  torque: 3593.5198254874795
  posture: 104.76686775251206
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1291649154587802e-07
    stance_foot_height_m: 6.334164121685193e-08
    rod_closure_m: 3.495004285980485e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4262588697061638e-07
    average_torso_yaw_rad: 3.076565810976057e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.7944636020965955e-11
    touchdown_foot_height_m: 2.018267497572168e-12
    impact_velocity_xy_mps: 9.01114773077527e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.306066779870889e-14
  worst_violation: 3.076565810976057e-07
  forward_simulation:
    pelvis_deviation_m: 4.9245190067092364e-08
    swing_foot_deviation_m: 4.945822293427211e-07
    forward_sim_deviation_m: 4.945822293427211e-07
    integrator_steps: 104
  forward_sim_deviation_m: 4.945822293427211e-07
  periodicity_residual: 4.252526553116809e-09
  dynamics_residual_N: 0.05069366859311142
  pair:
    periodicity_a_to_b: 4.252526553116809e-09
    periodicity_b_to_a: 4.141268272750409e-09
    average_sagittal_velocity_mps: -0.4000000000000004
    average_lateral_velocity_mps: -0.09999999999999969
    average_sagittal_velocity_error_mps: 3.885780586188048e-16
    average_lateral_velocity_error_mps: 3.191891195797325e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_p0_10
step_cost:
  total: 3683.0038727741958
  torque: 3580.2792264432733
  posture: 102.72464633092258
problem_key: 3fa73f4f091a64f2
