problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.1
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
iterations: 14
solve_time_s: 6.029750157998933
dynamics_time_s: 1.3016859789713635
cost:
  total: 4298.309821680168
  torque: 4219.947030051146
  posture: 78.36279162902176
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1232384794501726e-07
    stance_foot_height_m: 8.587844392560218e-08
    rod_closure_m: 6.291067666808203e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0188064910772005e-07
    average_torso_yaw_rad: 2.6632876370751533e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.8746602960345043e-10
    touchdown_foot_height_m: 2.58618959581014e-11
    impact_velocity_xy_mps: 1.4141155260660732e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.6120438317557273e-13
  worst_violation: 2.6632876370751533e-07
  forward_simulation:
    pelvis_deviation_m: 1.3411462535677753e-07
    swing_foot_deviation_m: 1.080497274877648e-06
    forward_sim_deviation_m: 1.080497274877648e-06
    integrator_steps: 109
  forward_sim_deviation_m: 1.080497274877648e-06
  periodicity_residual: 4.342823295422349e-09
  dynamics_residual_N: 0.040573024067100505
  pair:
    periodicity_a_to_b: 4.342823295422349e-09
    periodicity_b_to_a: 4.238781936560798e-09
    average_sagittal_velocity_mps: -0.2000000000000001
    average_lateral_velocity_mps: -0.10000000000000002
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_20_vy_p0_10_h_m0_10
step_cost:
  total: 4330.895682140676
  torque: 4251.488037375114
  posture: 79.40764476556215
problem_key: d18423c01305f7c3
