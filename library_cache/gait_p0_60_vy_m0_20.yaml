problem:
  speed_mps: 0.6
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
solve_time_s: 5.336359394997999
dynamics_time_s: 1.2180243910261197
cost:
  total: 3886.623410990579
  torque: 3742.742742731143
  posture: 143.88066825943565
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2695978719723389e-07
    stance_foot_height_m: 6.399490092706683e-08
    rod_closure_m: 3.9490077874404506e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3061842685288814e-07
    average_torso_yaw_rad: 3.9982891199491846e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.629890994346248e-13
    touchdown_foot_height_m: 6.6253946773287e-13
    impact_velocity_xy_mps: 1.0849395166989684e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.94999613415348e-14
  worst_violation: 3.9982891199491846e-07
  forward_simulation:
    pelvis_deviation_m: 2.798234633042806e-07
    swing_foot_deviation_m: 3.6523352446351643e-06
    forward_sim_deviation_m: 3.6523352446351643e-06
    integrator_steps: 109
  forward_sim_deviation_m: 3.6523352446351643e-06
  periodicity_residual: 4.362708194705078e-09
  dynamics_residual_N: 0.09094196313747815
  pair:
    periodicity_a_to_b: 4.362708194705078e-09
    periodicity_b_to_a: 4.336367487312032e-09
    average_sagittal_velocity_mps: 0.5999999999999993
    average_lateral_velocity_mps: -0.19999999999999996
    average_sagittal_velocity_error_mps: 6.661338147750939e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_20
step_cost:
  total: 3875.6849783094444
  torque: 3728.83961433366
  posture: 146.84536397578458
problem_key: b9707755e9a88cda
