problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.2
  step_height_m: 0.05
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
iterations: 11
solve_time_s: 2.7237874189959257
dynamics_time_s: 0.6413113180242362
cost:
  total: 4278.991570370443
  torque: 4197.5576381394
  posture: 81.43393223104202
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.816737581684997e-08
    stance_foot_height_m: 5.8545482323202336e-08
    rod_closure_m: 5.4799165205565714e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 4.3517400922856174e-08
    average_torso_yaw_rad: 3.248529799538191e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.338093167976079e-12
    touchdown_foot_height_m: 6.741690539158185e-13
    impact_velocity_xy_mps: 1.662896946877379e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.149037000748649e-14
  worst_violation: 3.248529799538191e-07
  forward_simulation:
    pelvis_deviation_m: 7.811375882708082e-08
    swing_foot_deviation_m: 2.1247382391582203e-06
    forward_sim_deviation_m: 2.1247382391582203e-06
    integrator_steps: 114
  forward_sim_deviation_m: 2.1247382391582203e-06
  periodicity_residual: 4.133356767965779e-09
  dynamics_residual_N: 0.04131300207336608
  pair:
    periodicity_a_to_b: 4.087572502697867e-09
    periodicity_b_to_a: 4.133356767965779e-09
    average_sagittal_velocity_mps: 0.20000000000000012
    average_lateral_velocity_mps: -0.20000000000000007
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_20_h_p0_05
step_cost:
  total: 4190.708788747074
  torque: 4110.784941017052
  posture: 79.92384773002225
problem_key: 573a3ab538f88b3b
