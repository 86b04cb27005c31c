problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.0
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
iterations: 24
solve_time_s: 4.070805497001857
dynamics_time_s: 1.2205246390440152
cost:
  total: 3986.3096077958717
  torque: 3906.068225774263
  posture: 80.24138202160866
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.170751343663624e-06
    stance_foot_height_m: 7.609143433465193e-07
    rod_closure_m: 1.0345835299574446e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.967350267754345e-06
    average_torso_yaw_rad: 2.2870762142294392e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.0418891753875176e-10
    touchdown_foot_height_m: 1.891534845421816e-11
    impact_velocity_xy_mps: 7.279565145124067e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.734723475976807e-16
    unit_quaternion: 9.11781761203656e-12
  worst_violation: 8.967350267754345e-06
  forward_simulation:
    pelvis_deviation_m: 8.280625867109092e-06
    swing_foot_deviation_m: 6.08994140134635e-05
    forward_sim_deviation_m: 6.08994140134635e-05
    integrator_steps: 100
  forward_sim_deviation_m: 6.08994140134635e-05
  periodicity_residual: 1.674744937174566e-08
  dynamics_residual_N: 0.168980247414515
initial_guess: warm-primal-dual
problem_key: f578f6b0f71618c6
