problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.2
  step_height_m: -0.1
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
iterations: 15
solve_time_s: 7.546869696001522
dynamics_time_s: 1.9556332290376304
cost:
  total: 4326.651600723245
  torque: 4223.797328744355
  posture: 102.85427197889044
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.727401933888928e-06
    stance_foot_height_m: 1.7274025999949871e-06
    rod_closure_m: 1.1062428750818754e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.458066035077417e-06
    average_torso_yaw_rad: 2.542729777551883e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.482768268764362e-12
    touchdown_foot_height_m: 4.875821968397531e-13
    impact_velocity_xy_mps: 3.212707877509047e-14
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-15
  worst_violation: 9.458066035077417e-06
  forward_simulation:
    pelvis_deviation_m: 7.831675162301845e-06
    swing_foot_deviation_m: 7.807016153992918e-05
    forward_sim_deviation_m: 7.807016153992918e-05
    integrator_steps: 99
  forward_sim_deviation_m: 7.807016153992918e-05
  periodicity_residual: 1.35859082650569e-07
  dynamics_residual_N: 0.1497381751711302
  pair:
    periodicity_a_to_b: 1.35859082650569e-07
    periodicity_b_to_a: 4.734229985814409e-08
    average_sagittal_velocity_mps: -0.3999999999999998
    average_lateral_velocity_mps: 0.20000000000000012
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_m0_20_h_m0_10
step_cost:
  total: 4271.836553619263
  torque: 4169.94070734749
  posture: 101.89584627177257
problem_key: a7227c1e213719b5
