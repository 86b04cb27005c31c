problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.3
  step_height_m: -0.05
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
iterations: 10
solve_time_s: 2.4581462599962833
dynamics_time_s: 0.5794148369895993
cost:
  total: 4290.24823576621
  torque: 4180.0072058743335
  posture: 110.24102989187665
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0336251357601078e-07
    stance_foot_height_m: 6.182277939581482e-08
    rod_closure_m: 4.1216918766906474e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 4.8549829790935527e-08
    average_torso_yaw_rad: 2.47227020779223e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.6740877099379994e-10
    touchdown_foot_height_m: 3.354098943031403e-11
    impact_velocity_xy_mps: 2.0723371369629762e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.6853185513809876e-13
  worst_violation: 2.47227020779223e-07
  forward_simulation:
    pelvis_deviation_m: 1.7660678992078754e-07
    swing_foot_deviation_m: 1.126431584723054e-06
    forward_sim_deviation_m: 1.126431584723054e-06
    integrator_steps: 112
  forward_sim_deviation_m: 1.126431584723054e-06
  periodicity_residual: 4.326248359554086e-09
  dynamics_residual_N: 0.044201268390128945
  pair:
    periodicity_a_to_b: 4.326248359554086e-09
    periodicity_b_to_a: 4.171322065538163e-09
    average_sagittal_velocity_mps: 0.2000000000000001
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_30_h_m0_05
step_cost:
  total: 4447.882547545916
  torque: 4336.475718285964
  posture: 111.40682925995256
problem_key: a275f495a0146b7b
