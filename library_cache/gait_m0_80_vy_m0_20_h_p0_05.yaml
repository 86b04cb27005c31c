problem:
  speed_mps: -0.8
  lateral_speed_mps: -0.2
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
solve_time_s: 27.48409182100295
dynamics_time_s: 7.735826852993341
cost:
  total: 4361.425578782163
  torque: 4213.631245648864
  posture: 147.794333133299
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.1834928054381697e-06
    stance_foot_height_m: 1.509649114841971e-06
    rod_closure_m: 2.3824386907733697e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.309806860107734e-05
    average_torso_yaw_rad: 4.77542290888873e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.4322005235124777e-13
    touchdown_foot_height_m: 7.473674457081358e-13
    impact_velocity_xy_mps: 2.2017110357097636e-14
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.554312234475219e-14
  worst_violation: 1.309806860107734e-05
  forward_simulation:
    pelvis_deviation_m: 1.4609668560148462e-05
    swing_foot_deviation_m: 0.00017786876047971837
    forward_sim_deviation_m: 0.00017786876047971837
    integrator_steps: 103
  forward_sim_deviation_m: 0.00017786876047971837
  periodicity_residual: 1.6282440132853182e-06
  dynamics_residual_N: 0.46628008722208847
  pair:
    periodicity_a_to_b: 2.4200786485906178e-08
    periodicity_b_to_a: 1.6282440132853182e-06
    average_sagittal_velocity_mps: -0.7999999999999999
    average_lateral_velocity_mps: -0.19999999999999998
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_p0_20_h_p0_05
step_cost:
  total: 4306.282947313525
  torque: 4162.307075324116
  posture: 143.97587198940855
problem_key: 5dbb7cac0d6c707a
