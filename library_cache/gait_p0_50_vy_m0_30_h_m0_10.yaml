problem:
  speed_mps: 0.5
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
iterations: 21
solve_time_s: 5.3500109990054625
dynamics_time_s: 1.3783645640141913
cost:
  total: 4502.031237194082
  torque: 4335.415881710927
  posture: 166.6153554831541
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.911517806493464e-08
    stance_foot_height_m: 9.526715344376768e-08
    rod_closure_m: 9.200562534061874e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.295801974149889e-08
    average_torso_yaw_rad: 1.835840989883146e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.2018488249946014e-12
    touchdown_foot_height_m: 7.052552986053229e-13
    impact_velocity_xy_mps: 9.27333210221093e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.3734794391857577e-14
  worst_violation: 1.835840989883146e-07
  forward_simulation:
    pelvis_deviation_m: 2.0548696230295127e-07
    swing_foot_deviation_m: 1.6109082736718893e-06
    forward_sim_deviation_m: 1.6109082736718893e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.6109082736718893e-06
  periodicity_residual: 4.408134968159061e-09
  dynamics_residual_N: 0.08578710569743464
  pair:
    periodicity_a_to_b: 4.408134968159061e-09
    periodicity_b_to_a: 4.312001422590583e-09
    average_sagittal_velocity_mps: 0.4999999999999974
    average_lateral_velocity_mps: -0.3000000000000005
    average_sagittal_velocity_error_mps: 2.609024107869118e-15
    average_lateral_velocity_error_mps: 4.996003610813204e-16
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_p0_30_h_m0_10
step_cost:
  total: 4582.074946456452
  torque: 4406.201794643359
  posture: 175.87315181309327
problem_key: 26547c9e7bbcc73d
