problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.2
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
iterations: 15
solve_time_s: 8.323392469996179
dynamics_time_s: 2.2304000229632948
cost:
  total: 4326.651600740089
  torque: 4223.79732876863
  posture: 102.85427197145847
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.097428686329006e-06
    stance_foot_height_m: 1.643932158054695e-06
    rod_closure_m: 1.1694456514277363e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.573226873540675e-06
    average_torso_yaw_rad: 2.5099738080710046e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.355997917635018e-12
    touchdown_foot_height_m: 1.177724584522366e-12
    impact_velocity_xy_mps: 1.5078910342580798e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.865174681370263e-14
  worst_violation: 8.573226873540675e-06
  forward_simulation:
    pelvis_deviation_m: 1.0750113103850156e-05
    swing_foot_deviation_m: 9.538895568415016e-05
    forward_sim_deviation_m: 9.538895568415016e-05
    integrator_steps: 99
  forward_sim_deviation_m: 9.538895568415016e-05
  periodicity_residual: 1.3585906255553226e-07
  dynamics_residual_N: 0.15988910170786852
  pair:
    periodicity_a_to_b: 4.7342142317496894e-08
    periodicity_b_to_a: 1.3585906255553226e-07
    average_sagittal_velocity_mps: -0.3999999999999997
    average_lateral_velocity_mps: -0.2000000000000001
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_20_h_m0_10
step_cost:
  total: 4381.466647813569
  torque: 4277.653950142817
  posture: 103.81269767075155
problem_key: c7e7b36901044bb0
