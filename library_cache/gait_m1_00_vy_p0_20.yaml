problem:
  speed_mps: -1.0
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
iterations: 47
solve_time_s: 20.175673594996624
dynamics_time_s: 5.991258793939778
cost:
  total: 4074.2836324924256
  torque: 3926.1282859156563
  posture: 148.1553465767688
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.319951257407805e-06
    stance_foot_height_m: 1.5857395524870865e-06
    rod_closure_m: 2.2188950676849117e-10
    friction_cone_N: 2.064460157004107e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1647734619051582e-05
    average_torso_yaw_rad: 2.5001263519956046e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.892532599014936e-11
    touchdown_foot_height_m: 6.657792372966043e-12
    impact_velocity_xy_mps: 1.26883573092762e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.884981308350689e-14
  worst_violation: 1.1647734619051582e-05
  forward_simulation:
    pelvis_deviation_m: 1.648153165318151e-05
    swing_foot_deviation_m: 0.0002455541904316407
    forward_sim_deviation_m: 0.0002455541904316407
    integrator_steps: 102
  forward_sim_deviation_m: 0.0002455541904316407
  periodicity_residual: 1.6584824608090187e-06
  dynamics_residual_N: 0.4393542878542025
  pair:
    periodicity_a_to_b: 1.6584824608090187e-06
    periodicity_b_to_a: 2.7213161279959763e-08
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: 0.19999999999999996
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_m0_20
step_cost:
  total: 4098.751373007031
  torque: 3947.6286386669344
  posture: 151.12273434009674
problem_key: c7a58d8b3c76baeb
