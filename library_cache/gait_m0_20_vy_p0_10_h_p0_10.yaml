problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.1
  step_height_m: 0.1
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
iterations: 16
solve_time_s: 7.10884862599778
dynamics_time_s: 1.78192633396975
cost:
  total: 4581.535295317664
  torque: 4501.962600078357
  posture: 79.57269523930768
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.697166188620375e-08
    stance_foot_height_m: 8.69680474233081e-08
    rod_closure_m: 1.1609879724261418e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.3865266303994e-08
    average_torso_yaw_rad: 3.2973817839479676e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.340222076206851e-11
    touchdown_foot_height_m: 2.1294771501700893e-12
    impact_velocity_xy_mps: 2.126969325493e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.3306690738754696e-15
  worst_violation: 3.2973817839479676e-07
  forward_simulation:
    pelvis_deviation_m: 1.0685769041963494e-07
    swing_foot_deviation_m: 2.9107205928532337e-06
    forward_sim_deviation_m: 2.9107205928532337e-06
    integrator_steps: 114
  forward_sim_deviation_m: 2.9107205928532337e-06
  periodicity_residual: 3.86911325200856e-09
  dynamics_residual_N: 0.06956513753175386
  pair:
    periodicity_a_to_b: 3.86911325200856e-09
    periodicity_b_to_a: 3.8335348229168176e-09
    average_sagittal_velocity_mps: -0.2000000000000001
    average_lateral_velocity_mps: 0.09999999999999999
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_20_vy_m0_10_h_p0_10
step_cost:
  total: 4615.557081659842
  torque: 4535.545557944179
  posture: 80.01152371566333
problem_key: 2022fcb37617b063
