problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.3
  step_height_m: 0.1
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
iterations: 9
solve_time_s: 7.40042348899442
dynamics_time_s: 2.3984737119753845
cost:
  total: 4820.99854153655
  torque: 4706.732143123146
  posture: 114.26639841340403
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 5.152710852635023e-06
    stance_foot_height_m: 1.4143867923949172e-06
    rod_closure_m: 2.351943084732966e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.275311531440672e-05
    average_torso_yaw_rad: 3.8720142487901305e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.0324499277207898e-11
    touchdown_foot_height_m: 1.9417800700693988e-12
    impact_velocity_xy_mps: 2.029567486294681e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.773159728050814e-15
  worst_violation: 1.275311531440672e-05
  forward_simulation:
    pelvis_deviation_m: 2.2110015185144954e-05
    swing_foot_deviation_m: 0.0001880788795820342
    forward_sim_deviation_m: 0.0001880788795820342
    integrator_steps: 102
  forward_sim_deviation_m: 0.0001880788795820342
  periodicity_residual: 1.8754142905308413e-08
  dynamics_residual_N: 0.19806201835210935
  pair:
    periodicity_a_to_b: 1.8754142905308413e-08
    periodicity_b_to_a: 1.6823301418611436e-08
    average_sagittal_velocity_mps: -0.20000000000000007
    average_lateral_velocity_mps: -0.29999999999999993
    average_sagittal_velocity_error_mps: 5.551115123125783e-17
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_p0_30_h_p0_10
step_cost:
  total: 4655.2500945879
  torque: 4541.562057663881
  posture: 113.68803692401916
problem_key: 0c845f97a1b2ae3b
