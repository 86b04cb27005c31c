problem:
  speed_mps: -1.0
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
iterations: 15
solve_time_s: 4.298098490995471
dynamics_time_s: 1.0087935000337893
cost:
  total: 4066.21320433272
  torque: 3917.3945959151233
  posture: 148.81860841759664
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5357610545774225e-07
    stance_foot_height_m: 1.4021952568499252e-07
    rod_closure_m: 6.080791425944199e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.9812166608937128e-07
    average_torso_yaw_rad: 2.38630739865563e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.0075457748406376e-11
    touchdown_foot_height_m: 3.1344232764851654e-12
    impact_velocity_xy_mps: 1.643740005219385e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.6134649999676185e-13
  worst_violation: 2.38630739865563e-07
  forward_simulation:
    pelvis_deviation_m: 7.625830670368407e-08
    swing_foot_deviation_m: 3.6204194761547754e-07
    forward_sim_deviation_m: 3.6204194761547754e-07
    integrator_steps: 100
  forward_sim_deviation_m: 3.6204194761547754e-07
  periodicity_residual: 4.311811074853011e-09
  dynamics_residual_N: 0.17628496626977253
  pair:
    periodicity_a_to_b: 4.311811074853011e-09
    periodicity_b_to_a: 4.00861949190201e-09
    average_sagittal_velocity_mps: -0.9999999999999994
    average_lateral_velocity_mps: -0.2000000000000004
    average_sagittal_velocity_error_mps: 5.551115123125783e-16
    average_lateral_velocity_error_mps: 3.885780586188048e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_20
step_cost:
  total: 4040.2184920008563
  torque: 3894.7375080610473
  posture: 145.4809839398091
problem_key: 16a1844187a4f593
