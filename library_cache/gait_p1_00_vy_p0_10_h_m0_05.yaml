problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.1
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
iterations: 10
solve_time_s: 4.773481828000513
dynamics_time_s: 1.3484225800057175
cost:
  total: 4478.445982509278
  torque: 4337.358736268758
  posture: 141.08724624051933
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.66784258666497e-06
    stance_foot_height_m: 1.153037557433123e-06
    rod_closure_m: 1.6210710551689544e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0250981800129225e-05
    average_torso_yaw_rad: 5.58961415180869e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.083178137165358e-11
    touchdown_foot_height_m: 9.906381270852194e-13
    impact_velocity_xy_mps: 7.337694037448661e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.4697132399987822e-12
  worst_violation: 1.0250981800129225e-05
  forward_simulation:
    pelvis_deviation_m: 6.225314780883373e-06
    swing_foot_deviation_m: 3.250525651458923e-05
    forward_sim_deviation_m: 3.250525651458923e-05
    integrator_steps: 102
  forward_sim_deviation_m: 3.250525651458923e-05
  periodicity_residual: 3.1008756007366856e-08
  dynamics_residual_N: 0.5947378546787583
  pair:
    periodicity_a_to_b: 2.667837240011295e-08
    periodicity_b_to_a: 3.1008756007366856e-08
    average_sagittal_velocity_mps: 1.0000000000000004
    average_lateral_velocity_mps: 0.1000000000000001
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 9.71445146547012e-17
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_m0_10_h_m0_05
step_cost:
  total: 4447.756904774075
  torque: 4309.372343068573
  posture: 138.38456170550182
problem_key: 97b1959626078ba9
