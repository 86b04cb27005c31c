problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.1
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
iterations: 15
solve_time_s: 5.2848565009990125
dynamics_time_s: 1.4466887019807473
cost:
  total: 4279.811031045536
  torque: 4138.343084562628
  posture: 141.4679464829078
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.335523830347298e-06
    stance_foot_height_m: 2.2483502173861747e-06
    rod_closure_m: 1.45354839276024e-10
    friction_cone_N: 2.07729031798407e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1297977241648957e-05
    average_torso_yaw_rad: 2.975530706355277e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.203440201150167e-11
    touchdown_foot_height_m: 2.803847432009121e-12
    impact_velocity_xy_mps: 2.722787273423677e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.43769498715119e-15
  worst_violation: 1.1297977241648957e-05
  forward_simulation:
    pelvis_deviation_m: 1.569333928657529e-05
    swing_foot_deviation_m: 0.0002011895257241927
    forward_sim_deviation_m: 0.0002011895257241927
    integrator_steps: 101
  forward_sim_deviation_m: 0.0002011895257241927
  periodicity_residual: 2.394711738351596e-07
  dynamics_residual_N: 0.3797844163283042
  pair:
    periodicity_a_to_b: 2.394711738351596e-07
    periodicity_b_to_a: 3.216989380439017e-08
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: 0.09999999999999998
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_m1_00_vy_m0_10_h_m0_05
step_cost:
  total: 4266.6484088990865
  torque: 4124.9973779483025
  posture: 141.65103095078365
problem_key: 8398f8f3766657bd
