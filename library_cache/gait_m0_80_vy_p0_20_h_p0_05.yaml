problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.2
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
iterations: 31
solve_time_s: 26.633506906997354
dynamics_time_s: 7.588398371022777
cost:
  total: 4361.425578776258
  torque: 4213.631245656567
  posture: 147.79433311969058
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.197004835918781e-06
    stance_foot_height_m: 1.6010161268953382e-06
    rod_closure_m: 3.292379702202197e-10
    friction_cone_N: 2.756890098084701e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.287175989479555e-05
    average_torso_yaw_rad: 4.784479018575755e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.196910253894838e-11
    touchdown_foot_height_m: 5.794247026624788e-12
    impact_velocity_xy_mps: 1.1147012132783907e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.0190073491430667e-14
  worst_violation: 1.287175989479555e-05
  forward_simulation:
    pelvis_deviation_m: 1.8184359236327433e-05
    swing_foot_deviation_m: 0.0002452976119336638
    forward_sim_deviation_m: 0.0002452976119336638
    integrator_steps: 101
  forward_sim_deviation_m: 0.0002452976119336638
  periodicity_residual: 1.6282440592485514e-06
  dynamics_residual_N: 0.4359356241594341
  pair:
    periodicity_a_to_b: 1.6282440592485514e-06
    periodicity_b_to_a: 2.4200789594530647e-08
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_m0_20_h_p0_05
step_cost:
  total: 4416.568210274977
  torque: 4264.955416012295
  posture: 151.61279426268132
problem_key: 65035f9df7de58f5
