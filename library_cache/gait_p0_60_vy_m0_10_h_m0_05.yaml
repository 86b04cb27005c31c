problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.1
  step_height_m: -0.05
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
iterations: 11
solve_time_s: 2.635829899001692
dynamics_time_s: 0.6850566430148319
cost:
  total: 4174.594988302588
  torque: 4038.8166363119562
  posture: 135.77835199063108
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.307661131573102e-06
    stance_foot_height_m: 6.536545539975736e-07
    rod_closure_m: 1.1699785584795563e-10
    friction_cone_N: 5.0541430646498956e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.897942258186529e-06
    average_torso_yaw_rad: 4.553359137822585e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.4276071927721274e-11
    touchdown_foot_height_m: 4.997315061761043e-12
    impact_velocity_xy_mps: 5.697545213401156e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.278000259067994e-13
  worst_violation: 9.897942258186529e-06
  forward_simulation:
    pelvis_deviation_m: 6.883208085556549e-06
    swing_foot_deviation_m: 3.801279893127486e-05
    forward_sim_deviation_m: 3.801279893127486e-05
    integrator_steps: 100
  forward_sim_deviation_m: 3.801279893127486e-05
  periodicity_residual: 2.4548965527060318e-08
  dynamics_residual_N: 0.4083930042704882
  pair:
    periodicity_a_to_b: 2.4548965527060318e-08
    periodicity_b_to_a: 2.15083300059149e-08
    average_sagittal_velocity_mps: 0.6000000000000013
    average_lateral_velocity_mps: -0.09999999999999998
    average_sagittal_velocity_error_mps: 1.3322676295501878e-15
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_60_vy_p0_10_h_m0_05
step_cost:
  total: 4205.0944898318985
  torque: 4066.673594177228
  posture: 138.42089565466998
problem_key: 92bf65de78bd6252
