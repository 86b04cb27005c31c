problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.2
  step_height_m: 0.0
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
solve_time_s: 5.208684811004787
dynamics_time_s: 1.1591433030116605
cost:
  total: 3851.5206776925124
  torque: 3778.717531940716
  posture: 72.80314575179645
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 6.783709988189557e-08
    stance_foot_height_m: 4.257126523521393e-08
    rod_closure_m: 2.3299695506295848e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 3.035645630596039e-08
    average_torso_yaw_rad: 2.8094406914815095e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.095029468461214e-12
    touchdown_foot_height_m: 6.304123889577795e-13
    impact_velocity_xy_mps: 9.761948627923234e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.9984014443252818e-15
  worst_violation: 2.8094406914815095e-07
  forward_simulation:
    pelvis_deviation_m: 1.0025983613574009e-07
    swing_foot_deviation_m: 1.0414069688602896e-06
    forward_sim_deviation_m: 1.0414069688602896e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.0414069688602896e-06
  periodicity_residual: 4.29337532192875e-09
  dynamics_residual_N: 0.02689429961682066
  pair:
    periodicity_a_to_b: 4.29337532192875e-09
    periodicity_b_to_a: 4.180008339460528e-09
    average_sagittal_velocity_mps: 0.19999999999999996
    average_lateral_velocity_mps: -0.2000000000000001
    average_sagittal_velocity_error_mps: 5.551115123125783e-17
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_20
step_cost:
  total: 3846.747531693428
  torque: 3773.9325994658293
  posture: 72.81493222759855
problem_key: be3c91b501bbba16
