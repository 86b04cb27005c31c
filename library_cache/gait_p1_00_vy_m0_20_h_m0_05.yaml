problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.2
  step_height_m: -0.05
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
iterations: 11
solve_time_s: 9.37508030400204
dynamics_time_s: 2.781924501010508
cost:
  total: 4506.360487063355
  torque: 4351.745459382814
  posture: 154.61502768054103
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.620257077146082e-06
    stance_foot_height_m: 1.2357429105200324e-06
    rod_closure_m: 1.7376655669920638e-10
    friction_cone_N: 5.526732109253301e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0033883766595033e-05
    average_torso_yaw_rad: 5.540005654301305e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.427744227654192e-11
    touchdown_foot_height_m: 7.442317595529602e-12
    impact_velocity_xy_mps: 2.986576264074614e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.483702463810914e-14
  worst_violation: 1.0033883766595033e-05
  forward_simulation:
    pelvis_deviation_m: 8.176934877910033e-06
    swing_foot_deviation_m: 6.994424584051146e-05
    forward_sim_deviation_m: 6.994424584051146e-05
    integrator_steps: 102
  forward_sim_deviation_m: 6.994424584051146e-05
  periodicity_residual: 3.170777018723925e-08
  dynamics_residual_N: 0.5663706083710807
  pair:
    periodicity_a_to_b: 3.170777018723925e-08
    periodicity_b_to_a: 2.392161890796274e-08
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: -0.2000000000000001
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_20_h_m0_05
step_cost:
  total: 4567.363907257491
  torque: 4407.367669382897
  posture: 159.99623787459396
problem_key: 1a0de36cb21df217
