problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.2
  step_height_m: 0.05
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
iterations: 14
solve_time_s: 11.324791286999243
dynamics_time_s: 2.9176995309535414
cost:
  total: 4351.785529699262
  torque: 4203.315927547186
  posture: 148.46960215207525
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7478624629585493e-07
    stance_foot_height_m: 1.2990458588685305e-07
    rod_closure_m: 7.887734909672872e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2643677540730277e-07
    average_torso_yaw_rad: 4.6328142594930215e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.366771534208181e-11
    touchdown_foot_height_m: 7.902414833615978e-12
    impact_velocity_xy_mps: 1.4647196650008354e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0524914273446484e-13
  worst_violation: 4.6328142594930215e-07
  forward_simulation:
    pelvis_deviation_m: 2.9523564040159775e-07
    swing_foot_deviation_m: 3.4216147306473558e-06
    forward_sim_deviation_m: 3.4216147306473558e-06
    integrator_steps: 104
  forward_sim_deviation_m: 3.4216147306473558e-06
  periodicity_residual: 4.128816177839667e-09
  dynamics_residual_N: 0.05452335654834073
  pair:
    periodicity_a_to_b: 3.91554033640773e-09
    periodicity_b_to_a: 4.128816177839667e-09
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_m0_20_h_p0_05
step_cost:
  total: 4407.158865939756
  torque: 4254.349710865515
  posture: 152.80915507424064
problem_key: 247814124ddf1e26
