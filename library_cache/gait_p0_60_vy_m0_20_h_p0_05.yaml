problem:
  speed_mps: 0.6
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
iterations: 12
solve_time_s: 9.532022578001488
dynamics_time_s: 2.640214828956232
cost:
  total: 4339.55044921678
  torque: 4192.945528873968
  posture: 146.60492034281282
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.477646248902343e-06
    stance_foot_height_m: 1.2001602090541685e-06
    rod_closure_m: 1.9434664988438044e-10
    friction_cone_N: 3.377328046155695e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1533328251159777e-05
    average_torso_yaw_rad: 4.7348431520813014e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.5447368988847278e-11
    touchdown_foot_height_m: 1.7943702079747936e-12
    impact_velocity_xy_mps: 3.494010636373446e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.1958437552457326e-14
  worst_violation: 1.1533328251159777e-05
  forward_simulation:
    pelvis_deviation_m: 1.1617529074396596e-05
    swing_foot_deviation_m: 7.157789193689901e-05
    forward_sim_deviation_m: 7.157789193689901e-05
    integrator_steps: 101
  forward_sim_deviation_m: 7.157789193689901e-05
  periodicity_residual: 2.6559148214033712e-08
  dynamics_residual_N: 0.5634910525013694
  pair:
    periodicity_a_to_b: 2.6559148214033712e-08
    periodicity_b_to_a: 1.9795538319655748e-08
    average_sagittal_velocity_mps: 0.6000000000000001
    average_lateral_velocity_mps: -0.19999999999999968
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 3.3306690738754696e-16
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_20_h_p0_05
step_cost:
  total: 4318.0258301894955
  torque: 4167.621213259018
  posture: 150.40461693047743
problem_key: dcddd54e4b6e0f40
