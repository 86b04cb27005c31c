problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.2
  step_height_m: 0.0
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
iterations: 48
solve_time_s: 30.756147059000796
dynamics_time_s: 8.857019646027766
cost:
  total: 3913.649347317155
  torque: 3766.3058459376416
  posture: 147.34350137951392
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.206681469482663e-06
    stance_foot_height_m: 1.2594354122374973e-06
    rod_closure_m: 2.0825663415990903e-10
    friction_cone_N: 2.0098603126985634e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0283476268670738e-05
    average_torso_yaw_rad: 4.841035456954867e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.319565571084927e-11
    touchdown_foot_height_m: 5.875945563449392e-12
    impact_velocity_xy_mps: 7.120770986746017e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.6415315207705135e-14
  worst_violation: 1.0283476268670738e-05
  forward_simulation:
    pelvis_deviation_m: 1.235629009269339e-05
    swing_foot_deviation_m: 0.000185872408264791
    forward_sim_deviation_m: 0.000185872408264791
    integrator_steps: 102
  forward_sim_deviation_m: 0.000185872408264791
  periodicity_residual: 1.0595859227802151e-06
  dynamics_residual_N: 0.42905313534491896
  pair:
    periodicity_a_to_b: 1.0595859227802151e-06
    periodicity_b_to_a: 2.3982972607861086e-08
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: 0.19999999999999993
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_m0_20
step_cost:
  total: 3963.9471287166944
  torque: 3813.776943737046
  posture: 150.1701849796483
problem_key: fcf41451d2fd55ec
