problem:
  speed_mps: 0.6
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
iterations: 17
solve_time_s: 4.29483297799743
dynamics_time_s: 1.1030278379985248
cost:
  total: 4250.201498534166
  torque: 4078.8923998465493
  posture: 171.30909868761637
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.311488093819202e-07
    stance_foot_height_m: 8.371208021912269e-08
    rod_closure_m: 5.5631499407127194e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.13927067541734e-08
    average_torso_yaw_rad: 3.108688969915771e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.351102668047813e-12
    touchdown_foot_height_m: 8.922654282095266e-13
    impact_velocity_xy_mps: 1.0172598874369498e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.463096558993129e-14
  worst_violation: 3.108688969915771e-07
  forward_simulation:
    pelvis_deviation_m: 2.3059147112737606e-07
    swing_foot_deviation_m: 2.3936243014335426e-06
    forward_sim_deviation_m: 2.3936243014335426e-06
    integrator_steps: 108
  forward_sim_deviation_m: 2.3936243014335426e-06
  periodicity_residual: 4.438623690816712e-09
  dynamics_residual_N: 0.09758939454302151
  pair:
    periodicity_a_to_b: 4.438623690816712e-09
    periodicity_b_to_a: 4.392251007345749e-09
    average_sagittal_velocity_mps: 0.5999999999999996
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_30_h_m0_05
step_cost:
  total: 4330.108215375314
  torque: 4151.748604162847
  posture: 178.35961121246692
problem_key: 021fdb14aa444108
