problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.2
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
iterations: 14
solve_time_s: 7.862452850000409
dynamics_time_s: 2.0895173790340777
cost:
  total: 4047.2950047984614
  torque: 3949.667402390531
  posture: 97.62760240793045
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.642341144511561e-06
    stance_foot_height_m: 9.96458144074397e-07
    rod_closure_m: 9.553313695676025e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.151077833522357e-06
    average_torso_yaw_rad: 2.6485060562221607e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.0344568295856425e-12
    touchdown_foot_height_m: 3.8573311211820283e-13
    impact_velocity_xy_mps: 5.040781160536856e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.218847493575595e-15
  worst_violation: 9.151077833522357e-06
  forward_simulation:
    pelvis_deviation_m: 8.482136669348737e-06
    swing_foot_deviation_m: 8.881869555697848e-05
    forward_sim_deviation_m: 8.881869555697848e-05
    integrator_steps: 101
  forward_sim_deviation_m: 8.881869555697848e-05
  periodicity_residual: 1.0884843587577464e-07
  dynamics_residual_N: 0.1630307570602696
  pair:
    periodicity_a_to_b: 1.0884843587577464e-07
    periodicity_b_to_a: 4.962484569798198e-08
    average_sagittal_velocity_mps: -0.40000000000000036
    average_lateral_velocity_mps: 0.20000000000000007
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_m0_20_h_m0_05
step_cost:
  total: 3993.164546636809
  torque: 3896.1069672219837
  posture: 97.05757941482534
problem_key: 65a9f582fae5a1f2
