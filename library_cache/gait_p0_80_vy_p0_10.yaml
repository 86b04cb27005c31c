problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.1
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
iterations: 14
solve_time_s: 3.3516304129952914
dynamics_time_s: 0.7878435739694396
cost:
  total: 4002.7832636186204
  torque: 3866.4501591899134
  posture: 136.3331044287069
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.245772103530829e-07
    stance_foot_height_m: 1.2457721839526092e-07
    rod_closure_m: 4.9652060241101026e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.023783175415767e-07
    average_torso_yaw_rad: 5.199567713605295e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.999706036742938e-13
    touchdown_foot_height_m: 2.731287418455963e-13
    impact_velocity_xy_mps: 8.995016157701402e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2656542480726785e-14
  worst_violation: 5.199567713605295e-07
  forward_simulation:
    pelvis_deviation_m: 7.85198472934951e-07
    swing_foot_deviation_m: 1.4715785976481482e-05
    forward_sim_deviation_m: 1.4715785976481482e-05
    integrator_steps: 99
  forward_sim_deviation_m: 1.4715785976481482e-05
  periodicity_residual: 4.2877053019196865e-09
  dynamics_residual_N: 0.31035552415640133
  pair:
    periodicity_a_to_b: 4.2877053019196865e-09
    periodicity_b_to_a: 4.287422417093012e-09
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: 0.10000000000000005
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 4.163336342344337e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_80_vy_m0_10
step_cost:
  total: 4012.506689530527
  torque: 3877.365024480232
  posture: 135.14166505029527
problem_key: f01558dc9823f51d
