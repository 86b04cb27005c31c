problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.2
  step_height_m: 0.1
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
iterations: 13
solve_time_s: 12.459401915002672
dynamics_time_s: 3.928707169055997
cost:
  total: 5091.57919837133
  torque: 4923.638241203313
  posture: 167.94095716801775
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.442050559479548e-06
    stance_foot_height_m: 2.2086980392757583e-06
    rod_closure_m: 3.4559377581899753e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2937587235597604e-05
    average_torso_yaw_rad: 6.568511730993716e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.3026832806059414e-12
    touchdown_foot_height_m: 5.401096236923308e-13
    impact_velocity_xy_mps: 1.205213706612085e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.8340884366807586e-13
  worst_violation: 1.2937587235597604e-05
  forward_simulation:
    pelvis_deviation_m: 1.351662299342292e-05
    swing_foot_deviation_m: 4.3239844151606984e-05
    forward_sim_deviation_m: 4.3239844151606984e-05
    integrator_steps: 103
  forward_sim_deviation_m: 4.3239844151606984e-05
  periodicity_residual: 2.300415857803273e-08
  dynamics_residual_N: 0.6577931344563623
  pair:
    periodicity_a_to_b: 1.9119690719549e-08
    periodicity_b_to_a: 2.300415857803273e-08
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: 0.19999999999999934
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 6.661338147750939e-16
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_20_h_p0_10
step_cost:
  total: 5113.1735901922075
  torque: 4949.374658053061
  posture: 163.79893213914704
problem_key: 349885b51b53ba03
