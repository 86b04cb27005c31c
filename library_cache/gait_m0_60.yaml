problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.0
  step_height_m: 0.0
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
iterations: 14
solve_time_s: 1.9697416009948938
dynamics_time_s: 0.531019369031128
cost:
  total: 3751.8766584765885
  torque: 3622.5367827923083
  posture: 129.33987568428037
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2267254305420305e-07
    stance_foot_height_m: 7.879071256544634e-08
    rod_closure_m: 4.137734599396481e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.386929868340127e-07
    average_torso_yaw_rad: 4.773411271303705e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.1031348781105502e-11
    touchdown_foot_height_m: 2.61320132199927e-12
    impact_velocity_xy_mps: 2.0697114161416508e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 6.661338147750939e-16
    unit_quaternion: 4.260369834696576e-12
  worst_violation: 4.773411271303705e-07
  forward_simulation:
    pelvis_deviation_m: 1.3462400569058405e-07
    swing_foot_deviation_m: 5.44033003959863e-06
    forward_sim_deviation_m: 5.44033003959863e-06
    integrator_steps: 104
  forward_sim_deviation_m: 5.44033003959863e-06
  periodicity_residual: 4.207821036050774e-09
  dynamics_residual_N: 0.0993130256922985
initial_guess: warm-primal-dual
problem_key: 7b5928a8bfdafc88
