problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.1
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
iterations: 15
solve_time_s: 3.933291219000239
dynamics_time_s: 0.9148987689768546
cost:
  total: 4194.997911059985
  torque: 4080.2142044534917
  posture: 114.7837066064932
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2544703648087463e-07
    stance_foot_height_m: 5.865009377464814e-08
    rod_closure_m: 7.612888097696668e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.786883667406001e-07
    average_torso_yaw_rad: 3.1164164482734916e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.504134261561648e-13
    touchdown_foot_height_m: 1.865105292431224e-13
    impact_velocity_xy_mps: 1.55876903181959e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.5787371410169726e-13
  worst_violation: 3.1164164482734916e-07
  forward_simulation:
    pelvis_deviation_m: 1.8184427463667174e-07
    swing_foot_deviation_m: 2.269078405339986e-06
    forward_sim_deviation_m: 2.269078405339986e-06
    integrator_steps: 104
  forward_sim_deviation_m: 2.269078405339986e-06
  periodicity_residual: 4.063400282916518e-09
  dynamics_residual_N: 0.0697774252656087
  pair:
    periodicity_a_to_b: 4.063400282916518e-09
    periodicity_b_to_a: 4.018263055627358e-09
    average_sagittal_velocity_mps: 0.4000000000000005
    average_lateral_velocity_mps: 0.10000000000000003
    average_sagittal_velocity_error_mps: 4.996003610813204e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_m0_10_h_p0_05
step_cost:
  total: 4206.033043036432
  torque: 4093.684844294823
  posture: 112.34819874160914
problem_key: 4af0bdb8f6247f32
