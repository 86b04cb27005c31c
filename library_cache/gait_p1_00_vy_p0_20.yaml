problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.2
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
iterations: 11
solve_time_s: 11.906304535004892
dynamics_time_s: 3.800299909977184
cost:
  total: 4228.54698181182
  torque: 4076.828164825718
  posture: 151.7188169861011
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.82767053316757e-06
    stance_foot_height_m: 1.2354565808517237e-06
    rod_closure_m: 1.566548002429613e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.587500164495761e-06
    average_torso_yaw_rad: 6.40490472113113e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.7346128288402578e-11
    touchdown_foot_height_m: 3.0400820749676427e-12
    impact_velocity_xy_mps: 9.917844323581448e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.4699352846037073e-13
  worst_violation: 9.587500164495761e-06
  forward_simulation:
    pelvis_deviation_m: 8.052367005689714e-06
    swing_foot_deviation_m: 3.2649417607335084e-05
    forward_sim_deviation_m: 3.2649417607335084e-05
    integrator_steps: 102
  forward_sim_deviation_m: 3.2649417607335084e-05
  periodicity_residual: 2.708126611850048e-08
  dynamics_residual_N: 0.6563296117213042
  pair:
    periodicity_a_to_b: 2.2007749844732416e-08
    periodicity_b_to_a: 2.708126611850048e-08
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_20
step_cost:
  total: 4250.369888339727
  torque: 4101.326818588898
  posture: 149.04306975082903
problem_key: 3008f9bc885c5ee1
