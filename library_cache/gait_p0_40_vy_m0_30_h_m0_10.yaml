problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.3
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
iterations: 20
solve_time_s: 6.157291902003635
dynamics_time_s: 1.7287475669800187
cost:
  total: 4530.911297546987
  torque: 4417.715999295295
  posture: 113.19529825169352
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0144120339561358e-07
    stance_foot_height_m: 8.43841635386755e-08
    rod_closure_m: 7.63782370682975e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 5.5229703452392515e-08
    average_torso_yaw_rad: 2.0619509879845946e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2265531719008892e-12
    touchdown_foot_height_m: 4.076045057033184e-13
    impact_velocity_xy_mps: 2.6031482525112892e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.8096635301390052e-13
  worst_violation: 2.0619509879845946e-07
  forward_simulation:
    pelvis_deviation_m: 2.0622777430762846e-07
    swing_foot_deviation_m: 9.943304549406027e-07
    forward_sim_deviation_m: 9.943304549406027e-07
    integrator_steps: 112
  forward_sim_deviation_m: 9.943304549406027e-07
  periodicity_residual: 4.223733252040063e-09
  dynamics_residual_N: 0.07332094552484492
  pair:
    periodicity_a_to_b: 4.223733252040063e-09
    periodicity_b_to_a: 4.090502936371365e-09
    average_sagittal_velocity_mps: 0.39999999999999813
    average_lateral_velocity_mps: -0.3000000000000009
    average_sagittal_velocity_error_mps: 1.887379141862766e-15
    average_lateral_velocity_error_mps: 8.881784197001252e-16
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_30_h_m0_10
step_cost:
  total: 4654.135422523132
  torque: 4537.950924883611
  posture: 116.18449763952069
problem_key: 3760f80fc794d8ac
