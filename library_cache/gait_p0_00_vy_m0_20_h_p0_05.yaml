problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.2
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
iterations: 8
solve_time_s: 3.954259277001256
dynamics_time_s: 0.9988457129584276
cost:
  total: 4289.388255659967
  torque: 4208.568830612454
  posture: 80.8194250475135
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.634956140198154e-06
    stance_foot_height_m: 1.311410315951722e-06
    rod_closure_m: 1.6385226508930373e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.966258126111369e-06
    average_torso_yaw_rad: 3.2223443180423843e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.57046812474307e-11
    touchdown_foot_height_m: 4.558360633399872e-12
    impact_velocity_xy_mps: 1.066705057617412e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.552713678800501e-13
  worst_violation: 8.966258126111369e-06
  forward_simulation:
    pelvis_deviation_m: 1.5864523056472815e-05
    swing_foot_deviation_m: 0.00012328323769676333
    forward_sim_deviation_m: 0.00012328323769676333
    integrator_steps: 100
  forward_sim_deviation_m: 0.00012328323769676333
  periodicity_residual: 1.6790888457407505e-08
  dynamics_residual_N: 0.17723891886129195
  pair:
    periodicity_a_to_b: 1.6790888457407505e-08
    periodicity_b_to_a: 1.4703741335608811e-08
    average_sagittal_velocity_mps: 1.9081958235744878e-16
    average_lateral_velocity_mps: -0.20000000000000018
    average_sagittal_velocity_error_mps: 1.9081958235744878e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_p0_20_h_p0_05
step_cost:
  total: 4193.20939117748
  torque: 4113.08588881558
  posture: 80.12350236189981
problem_key: d30161cffa0590a4
