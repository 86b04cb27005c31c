problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.3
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
iterations: 26
solve_time_s: 10.821619977999944
dynamics_time_s: 3.1543108261030284
cost:
  total: 4400.608392958028
  torque: 4228.787978210583
  posture: 171.82041474744508
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.4013585892129763e-06
    stance_foot_height_m: 2.4013617596907455e-06
    rod_closure_m: 1.2169909524573086e-10
    friction_cone_N: 3.15149754430366e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1504283788452604e-05
    average_torso_yaw_rad: 3.3552357269546907e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.789467564922546e-11
    touchdown_foot_height_m: 3.063035936001768e-12
    impact_velocity_xy_mps: 4.037881140561694e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.194245199571014e-14
  worst_violation: 1.1504283788452604e-05
  forward_simulation:
    pelvis_deviation_m: 9.048031559596381e-06
    swing_foot_deviation_m: 9.35918426652627e-05
    forward_sim_deviation_m: 9.35918426652627e-05
    integrator_steps: 99
  forward_sim_deviation_m: 9.35918426652627e-05
  periodicity_residual: 7.287790967369645e-07
  dynamics_residual_N: 0.24325443665308555
  pair:
    periodicity_a_to_b: 7.287790967369645e-07
    periodicity_b_to_a: 2.7353340315006136e-08
    average_sagittal_velocity_mps: -0.6000000000000032
    average_lateral_velocity_mps: 0.299999999999999
    average_sagittal_velocity_error_mps: 3.219646771412954e-15
    average_lateral_velocity_error_mps: 9.992007221626409e-16
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_30_h_m0_10
step_cost:
  total: 4346.320919678232
  torque: 4175.044204353935
  posture: 171.27671532429707
problem_key: f77aedb3fa6d71e4
