problem:
  speed_mps: -0.6
  lateral_speed_mps: -0.2
  step_height_m: 0.0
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
iterations: 18
solve_time_s: 18.142732744003297
dynamics_time_s: 6.438974518969189
cost:
  total: 3800.59133875309
  torque: 3657.8061911788527
  posture: 142.78514757423736
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.231573041980295e-06
    stance_foot_height_m: 6.633408885306502e-07
    rod_closure_m: 1.3522882813532533e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.65225220514648e-06
    average_torso_yaw_rad: 4.3547818433979993e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.190732178593566e-11
    touchdown_foot_height_m: 4.017189358940243e-12
    impact_velocity_xy_mps: 6.252138910756155e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.2744917888294367e-12
  worst_violation: 9.65225220514648e-06
  forward_simulation:
    pelvis_deviation_m: 8.841387850466672e-06
    swing_foot_deviation_m: 0.00010486191125923536
    forward_sim_deviation_m: 0.00010486191125923536
    integrator_steps: 103
  forward_sim_deviation_m: 0.00010486191125923536
  periodicity_residual: 4.218529262023374e-07
  dynamics_residual_N: 0.35706217395185647
  pair:
    periodicity_a_to_b: 2.560388717709472e-08
    periodicity_b_to_a: 4.218529262023374e-07
    average_sagittal_velocity_mps: -0.5999999999999985
    average_lateral_velocity_mps: -0.19999999999999962
    average_sagittal_velocity_error_mps: 1.4432899320127035e-15
    average_lateral_velocity_error_mps: 3.885780586188048e-16
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_p0_20
step_cost:
  total: 3760.562336484482
  torque: 3620.1689720042623
  posture: 140.39336448021953
problem_key: d040c45e62492f8b
