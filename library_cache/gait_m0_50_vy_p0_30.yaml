problem:
  speed_mps: -0.5
  lateral_speed_mps: 0.3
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
iterations: 15
solve_time_s: 3.9444936780055286
dynamics_time_s: 1.0753911740030162
cost:
  total: 3824.0650029683475
  torque: 3676.914562152597
  posture: 147.15044081575053
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.3862514284545e-06
    stance_foot_height_m: 4.915730289836717e-07
    rod_closure_m: 1.7509671490500978e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.982822563492906e-06
    average_torso_yaw_rad: 1.9819575157361538e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.6440546847534718e-11
    touchdown_foot_height_m: 1.4961504257726688e-12
    impact_velocity_xy_mps: 7.895216598552413e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.260059303211165e-14
  worst_violation: 9.982822563492906e-06
  forward_simulation:
    pelvis_deviation_m: 8.514036266480292e-06
    swing_foot_deviation_m: 0.00010214989038834193
    forward_sim_deviation_m: 0.00010214989038834193
    integrator_steps: 101
  forward_sim_deviation_m: 0.00010214989038834193
  periodicity_residual: 1.307440258835335e-07
  dynamics_residual_N: 0.30012916690033364
  pair:
    periodicity_a_to_b: 1.307440258835335e-07
    periodicity_b_to_a: 8.108705928933091e-08
    average_sagittal_velocity_mps: -0.5
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_m0_30
step_cost:
  total: 3866.9098593845574
  torque: 3714.785089133694
  posture: 152.1247702508634
problem_key: 03c72fe619b503e1
