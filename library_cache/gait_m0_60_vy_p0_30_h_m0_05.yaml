problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.3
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
iterations: 17
solve_time_s: 21.31714468500286
dynamics_time_s: 5.818971120977949
cost:
  total: 4125.905992201249
  torque: 3960.955415951595
  posture: 164.9505762496544
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.11824342191691e-06
    stance_foot_height_m: 1.6168189837934e-06
    rod_closure_m: 1.1915290976105553e-10
    friction_cone_N: 2.639281209968397e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1262154080661573e-05
    average_torso_yaw_rad: 3.532993510219724e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.427658028542764e-11
    touchdown_foot_height_m: 5.218027399056524e-12
    impact_velocity_xy_mps: 2.332267712290559e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.329692408575283e-13
  worst_violation: 1.1262154080661573e-05
  forward_simulation:
    pelvis_deviation_m: 9.692909235862836e-06
    swing_foot_deviation_m: 0.00011339684308748396
    forward_sim_deviation_m: 0.00011339684308748396
    integrator_steps: 101
  forward_sim_deviation_m: 0.00011339684308748396
  periodicity_residual: 6.783803408461075e-07
  dynamics_residual_N: 0.2887902159228517
  pair:
    periodicity_a_to_b: 6.783803408461075e-07
    periodicity_b_to_a: 2.821724229967737e-08
    average_sagittal_velocity_mps: -0.5999999999999925
    average_lateral_velocity_mps: 0.300000000000002
    average_sagittal_velocity_error_mps: 7.438494264988549e-15
    average_lateral_velocity_error_mps: 1.9984014443252818e-15
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_30_h_m0_05
step_cost:
  total: 4073.283712136425
  torque: 3908.10134004208
  posture: 165.18237209434483
problem_key: 8b48e83c68390a5f
