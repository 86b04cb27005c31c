problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.3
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
iterations: 18
solve_time_s: 4.955528349004453
dynamics_time_s: 1.1455746050341986
cost:
  total: 4267.587859055779
  torque: 4090.885278284194
  posture: 176.70258077158476
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7508913487118694e-07
    stance_foot_height_m: 1.5451405256661221e-07
    rod_closure_m: 7.198919238504686e-11
    friction_cone_N: 6.992000568355191e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 6.17560580854215e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.387683251672033e-07
    average_torso_yaw_rad: 5.547355428443465e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.52222069419234e-11
    touchdown_foot_height_m: 4.593506131023162e-12
    impact_velocity_xy_mps: 8.309686272411909e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.06314956838105e-12
  worst_violation: 6.17560580854215e-05
  forward_simulation:
    pelvis_deviation_m: 4.5313704045594095e-07
    swing_foot_deviation_m: 5.712290029795169e-06
    forward_sim_deviation_m: 5.712290029795169e-06
    integrator_steps: 105
  forward_sim_deviation_m: 5.712290029795169e-06
  periodicity_residual: 4.172783896194687e-09
  dynamics_residual_N: 0.17978220846734416
  pair:
    periodicity_a_to_b: 4.162258093742821e-09
    periodicity_b_to_a: 4.172783896194687e-09
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: -0.30000000000000016
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_30
step_cost:
  total: 4233.854232091583
  torque: 4054.2096081508275
  posture: 179.64462394075534
problem_key: f9126f5dd231e6fd
