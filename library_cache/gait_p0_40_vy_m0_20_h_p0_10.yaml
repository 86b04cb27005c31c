problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.2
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
solve_time_s: 3.7288304179965053
dynamics_time_s: 0.9158291899730102
cost:
  total: 4683.44826574378
  torque: 4575.5480681075405
  posture: 107.90019763624073
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.682890313693736e-08
    stance_foot_height_m: 8.030070659803545e-08
    rod_closure_m: 9.8292818329071e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.554746143631225e-08
    average_torso_yaw_rad: 3.5149002738921447e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.979415990759497e-13
    touchdown_foot_height_m: 6.68742838882963e-13
    impact_velocity_xy_mps: 8.66299523435976e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.993605777301127e-15
  worst_violation: 3.5149002738921447e-07
  forward_simulation:
    pelvis_deviation_m: 2.0886961812004845e-07
    swing_foot_deviation_m: 3.829216979192509e-06
    forward_sim_deviation_m: 3.829216979192509e-06
    integrator_steps: 112
  forward_sim_deviation_m: 3.829216979192509e-06
  periodicity_residual: 3.808631632296056e-09
  dynamics_residual_N: 0.08546269105454485
  pair:
    periodicity_a_to_b: 3.559090577809343e-09
    periodicity_b_to_a: 3.808631632296056e-09
    average_sagittal_velocity_mps: 0.4000000000000002
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 1.6653345369377348e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_20_h_p0_10
step_cost:
  total: 4630.322956398024
  torque: 4521.588231815126
  posture: 108.7347245828977
problem_key: 70572ac7effd22d0
