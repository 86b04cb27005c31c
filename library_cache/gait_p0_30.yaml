problem:
  speed_mps: 0.3
  lateral_speed_mps: 0.0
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
iterations: 12
solve_time_s: 1.4981609560054494
dynamics_time_s: 0.41089098097290844
cost:
  total: 3716.0504471455733
  torque: 3619.4030825078785
  posture: 96.64736463769468
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7554325917185087e-06
    stance_foot_height_m: 4.269504307388705e-07
    rod_closure_m: 1.35558564373639e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.433478987343427e-06
    average_torso_yaw_rad: 3.2141930266709005e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0214259789808165e-10
    touchdown_foot_height_m: 1.3413138655327117e-11
    impact_velocity_xy_mps: 9.481931086650908e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.4980018054066022e-15
    unit_quaternion: 2.5812907367139815e-11
  worst_violation: 9.433478987343427e-06
  forward_simulation:
    pelvis_deviation_m: 7.854344593263991e-06
    swing_foot_deviation_m: 4.2368280930428766e-05
    forward_sim_deviation_m: 4.2368280930428766e-05
    integrator_steps: 100
  forward_sim_deviation_m: 4.2368280930428766e-05
  periodicity_residual: 2.0452345150800966e-08
  dynamics_residual_N: 0.3219634566077545
initial_guess: warm-primal-dual
problem_key: 057f3c73cb9c9e5a
