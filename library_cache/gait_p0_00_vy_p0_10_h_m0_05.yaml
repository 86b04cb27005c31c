problem:
  speed_mps: 0.0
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
iterations: 10
solve_time_s: 5.307017891995201
dynamics_time_s: 1.3908667900032015
cost:
  total: 4051.4558011703502
  torque: 3981.7051979260405
  posture: 69.75060324431026
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.068482822387141e-06
    stance_foot_height_m: 8.6911031878939e-07
    rod_closure_m: 8.893741298976465e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.09187116744857e-06
    average_torso_yaw_rad: 2.37159430944986e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.3865846099676594e-11
    touchdown_foot_height_m: 4.000341724541556e-12
    impact_velocity_xy_mps: 4.396413788576581e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1324274851176597e-14
  worst_violation: 8.09187116744857e-06
  forward_simulation:
    pelvis_deviation_m: 8.381572008869451e-06
    swing_foot_deviation_m: 7.043727066638774e-05
    forward_sim_deviation_m: 7.043727066638774e-05
    integrator_steps: 100
  forward_sim_deviation_m: 7.043727066638774e-05
  periodicity_residual: 1.7293003251594996e-08
  dynamics_residual_N: 0.17101911372774126
  pair:
    periodicity_a_to_b: 1.503465862917608e-08
    periodicity_b_to_a: 1.7293003251594996e-08
    average_sagittal_velocity_mps: 3.469446951953614e-17
    average_lateral_velocity_mps: 0.10000000000000003
    average_sagittal_velocity_error_mps: 3.469446951953614e-17
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_00_vy_m0_10_h_m0_05
step_cost:
  total: 4014.403696434467
  torque: 3945.668200661208
  posture: 68.73549577325862
problem_key: e8a4d8409ca42e28
