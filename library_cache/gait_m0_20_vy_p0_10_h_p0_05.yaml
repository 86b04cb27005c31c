problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.1
  step_height_m: 0.05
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
iterations: 12
solve_time_s: 8.9292174949951
dynamics_time_s: 2.4592421100169304
cost:
  total: 4165.973327416222
  torque: 4091.0750136358383
  posture: 74.89831378038343
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.955341065507099e-06
    stance_foot_height_m: 8.872674442314543e-07
    rod_closure_m: 2.082443106843357e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.214093464291066e-06
    average_torso_yaw_rad: 3.043965173881401e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.881843856267063e-12
    touchdown_foot_height_m: 3.5187130986713555e-13
    impact_velocity_xy_mps: 1.7704085593372998e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-16
  worst_violation: 9.214093464291066e-06
  forward_simulation:
    pelvis_deviation_m: 1.4718198243067274e-05
    swing_foot_deviation_m: 0.00012629959500366157
    forward_sim_deviation_m: 0.00012629959500366157
    integrator_steps: 101
  forward_sim_deviation_m: 0.00012629959500366157
  periodicity_residual: 3.3408064092910195e-08
  dynamics_residual_N: 0.2246600269358776
  pair:
    periodicity_a_to_b: 3.3408064092910195e-08
    periodicity_b_to_a: 1.9064271383761877e-08
    average_sagittal_velocity_mps: -0.20000000000000004
    average_lateral_velocity_mps: 0.09999999999999991
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 9.71445146547012e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_20_vy_m0_10_h_p0_05
step_cost:
  total: 4200.351680304499
  torque: 4125.225002199961
  posture: 75.12667810453796
problem_key: 0f85357db235724f
