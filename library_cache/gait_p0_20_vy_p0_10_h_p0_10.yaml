problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.1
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
iterations: 14
solve_time_s: 3.3663509320031153
dynamics_time_s: 0.8208121870193281
cost:
  total: 4610.62774601309
  torque: 4529.572760567786
  posture: 81.05498544530334
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.353154235836048e-08
    stance_foot_height_m: 7.776381882873551e-08
    rod_closure_m: 1.0943923545170264e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2436017740292112e-07
    average_torso_yaw_rad: 3.5291715263011374e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.339948447774438e-11
    touchdown_foot_height_m: 3.6219360843858794e-12
    impact_velocity_xy_mps: 2.4721249732625322e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.326672684688674e-14
  worst_violation: 3.5291715263011374e-07
  forward_simulation:
    pelvis_deviation_m: 1.6303392249110251e-07
    swing_foot_deviation_m: 3.5433070008721763e-06
    forward_sim_deviation_m: 3.5433070008721763e-06
    integrator_steps: 113
  forward_sim_deviation_m: 3.5433070008721763e-06
  periodicity_residual: 3.948279703180901e-09
  dynamics_residual_N: 0.0750713118237627
  pair:
    periodicity_a_to_b: 3.948279703180901e-09
    periodicity_b_to_a: 3.815884053182117e-09
    average_sagittal_velocity_mps: 0.20000000000000012
    average_lateral_velocity_mps: 0.09999999999999995
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_20_vy_m0_10_h_p0_10
step_cost:
  total: 4644.988954039833
  torque: 4563.3007731361095
  posture: 81.68818090372328
problem_key: a193c2cd384e1545
