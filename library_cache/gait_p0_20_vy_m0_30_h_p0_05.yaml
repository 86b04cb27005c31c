problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.3
  step_height_m: 0.05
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
iterations: 7
solve_time_s: 6.247322691997397
dynamics_time_s: 1.698089006014925
cost:
  total: 4424.443538363182
  torque: 4314.886960243501
  posture: 109.55657811968123
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 5.710953175114275e-06
    stance_foot_height_m: 1.370052083810025e-06
    rod_closure_m: 1.615850786507167e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.495810747005883e-06
    average_torso_yaw_rad: 3.6409668515335804e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.513261246436516e-11
    touchdown_foot_height_m: 3.657740776930041e-12
    impact_velocity_xy_mps: 7.323752715393539e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.532107773982716e-13
  worst_violation: 9.495810747005883e-06
  forward_simulation:
    pelvis_deviation_m: 1.60492552809876e-05
    swing_foot_deviation_m: 0.00011988267645753224
    forward_sim_deviation_m: 0.00011988267645753224
    integrator_steps: 101
  forward_sim_deviation_m: 0.00011988267645753224
  periodicity_residual: 1.8153410996646357e-08
  dynamics_residual_N: 0.33975882408258684
  pair:
    periodicity_a_to_b: 1.8153410996646357e-08
    periodicity_b_to_a: 1.4913522417003833e-08
    average_sagittal_velocity_mps: 0.20000000000000032
    average_lateral_velocity_mps: -0.3000000000000001
    average_sagittal_velocity_error_mps: 3.0531133177191805e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_30_h_p0_05
step_cost:
  total: 4256.40307909444
  torque: 4148.750018120558
  posture: 107.65306097388202
problem_key: cefd88ee5708d188
