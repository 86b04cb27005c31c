problem:
  speed_mps: 0.0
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
iterations: 9
solve_time_s: 4.269497297995258
dynamics_time_s: 1.0851121729720035
cost:
  total: 4279.8645237623905
  torque: 4198.850492690351
  posture: 81.01403107203973
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.251295599559505e-08
    stance_foot_height_m: 6.78894876912639e-08
    rod_closure_m: 5.701261684976089e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.502714408647237e-08
    average_torso_yaw_rad: 3.093279110806535e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.554988013189823e-11
    touchdown_foot_height_m: 4.351949356440343e-12
    impact_velocity_xy_mps: 2.3780605197705473e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.395683899678261e-14
  worst_violation: 3.093279110806535e-07
  forward_simulation:
    pelvis_deviation_m: 7.151621230833808e-08
    swing_foot_deviation_m: 2.468210319040846e-06
    forward_sim_deviation_m: 2.468210319040846e-06
    integrator_steps: 112
  forward_sim_deviation_m: 2.468210319040846e-06
  periodicity_residual: 3.97320754075281e-09
  dynamics_residual_N: 0.035170411089421094
  pair:
    periodicity_a_to_b: 3.97320754075281e-09
    periodicity_b_to_a: 3.932183911814491e-09
    average_sagittal_velocity_mps: 1.734723475976807e-17
    average_lateral_velocity_mps: 0.20000000000000007
    average_sagittal_velocity_error_mps: 1.734723475976807e-17
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_m0_20_h_p0_05
step_cost:
  total: 4375.735001259554
  torque: 4293.578732387265
  posture: 82.15626887228942
problem_key: a842a39e4f7787fd
