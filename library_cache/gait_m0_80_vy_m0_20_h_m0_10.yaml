problem:
  speed_mps: -0.8
  lateral_speed_mps: -0.2
  step_height_m: -0.1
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
iterations: 15
solve_time_s: 9.66326307199779
dynamics_time_s: 2.2325147669762373
cost:
  total: 4426.414100386766
  torque: 4265.270564804892
  posture: 161.14353558187298
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.657154463513555e-07
    stance_foot_height_m: 1.6571555284949913e-07
    rod_closure_m: 8.97366625451923e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1823746442022698e-07
    average_torso_yaw_rad: 4.4755644417414885e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.3012682824046145e-12
    touchdown_foot_height_m: 8.184564137536654e-13
    impact_velocity_xy_mps: 9.855005700387665e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.064215547965432e-14
  worst_violation: 4.4755644417414885e-07
  forward_simulation:
    pelvis_deviation_m: 1.7084716469417964e-07
    swing_foot_deviation_m: 4.742304849091392e-06
    forward_sim_deviation_m: 4.742304849091392e-06
    integrator_steps: 95
  forward_sim_deviation_m: 4.742304849091392e-06
  periodicity_residual: 4.024673594393846e-09
  dynamics_residual_N: 0.22908767568186938
  pair:
    periodicity_a_to_b: 4.024673594393846e-09
    periodicity_b_to_a: 3.743011900425586e-09
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: -0.19999999999999998
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_p0_20_h_m0_10
step_cost:
  total: 4451.572760474222
  torque: 4291.2583733747315
  posture: 160.31438709949052
problem_key: 0a2a4e9e4c4a3ca3
