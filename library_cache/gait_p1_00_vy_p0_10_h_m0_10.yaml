problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.1
  step_height_m: -0.1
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
iterations: 13
solve_time_s: 3.097648641996784
dynamics_time_s: 0.7142232529949979
cost:
  total: 4774.173305127036
  torque: 4629.907614069869
  posture: 144.26569105716698
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5540998644925086e-07
    stance_foot_height_m: 1.3304900346733373e-07
    rod_closure_m: 1.2653422754027588e-10
    friction_cone_N: 1.6444081804242736e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.7749169316782723e-07
    average_torso_yaw_rad: 4.343898634523967e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.4366864363623263e-11
    touchdown_foot_height_m: 1.630917623174355e-12
    impact_velocity_xy_mps: 1.448532006148584e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.5075054799781356e-14
  worst_violation: 4.343898634523967e-07
  forward_simulation:
    pelvis_deviation_m: 3.7936215874974573e-07
    swing_foot_deviation_m: 2.5427575355688286e-06
    forward_sim_deviation_m: 2.5427575355688286e-06
    integrator_steps: 105
  forward_sim_deviation_m: 2.5427575355688286e-06
  periodicity_residual: 4.541818032777201e-09
  dynamics_residual_N: 0.1548325803690016
  pair:
    periodicity_a_to_b: 4.541818032777201e-09
    periodicity_b_to_a: 4.53444570780448e-09
    average_sagittal_velocity_mps: 1.0
    average_lateral_velocity_mps: 0.10000000000000005
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 4.163336342344337e-17
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_m0_10_h_m0_10
step_cost:
  total: 4744.115845418433
  torque: 4602.464955055632
  posture: 141.65089036280142
problem_key: ec1449b9f66ff449
