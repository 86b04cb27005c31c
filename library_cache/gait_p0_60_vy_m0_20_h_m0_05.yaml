problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.2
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
iterations: 12
solve_time_s: 10.29965543099388
dynamics_time_s: 2.974876332023996
cost:
  total: 4206.913578592205
  torque: 4059.916834950886
  posture: 146.99674364131914
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.623833279064014e-06
    stance_foot_height_m: 7.289009892122444e-07
    rod_closure_m: 1.1791356779866646e-10
    friction_cone_N: 2.867271123229109e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.93534894280275e-06
    average_torso_yaw_rad: 4.21849084647442e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0831996207434582e-10
    touchdown_foot_height_m: 1.0449738296891553e-11
    impact_velocity_xy_mps: 3.82804898890754e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.860379014346108e-14
  worst_violation: 9.93534894280275e-06
  forward_simulation:
    pelvis_deviation_m: 7.851587067091376e-06
    swing_foot_deviation_m: 4.921594793732045e-05
    forward_sim_deviation_m: 4.921594793732045e-05
    integrator_steps: 102
  forward_sim_deviation_m: 4.921594793732045e-05
  periodicity_residual: 2.889309169695764e-08
  dynamics_residual_N: 0.44765497104675234
  pair:
    periodicity_a_to_b: 2.889309169695764e-08
    periodicity_b_to_a: 2.1157753993250594e-08
    average_sagittal_velocity_mps: 0.5999999999999999
    average_lateral_velocity_mps: -0.20000000000000023
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.220446049250313e-16
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_20_h_m0_05
step_cost:
  total: 4266.174909209221
  torque: 4113.992923282221
  posture: 152.18198592699966
problem_key: 425e9382eee6365e
