problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.3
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
iterations: 7
solve_time_s: 3.807329216004291
dynamics_time_s: 0.8846085490222322
cost:
  total: 4432.9665678082365
  torque: 4318.3453487872175
  posture: 114.62121902101967
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 5.13896839580974e-06
    stance_foot_height_m: 1.2865901156886017e-06
    rod_closure_m: 1.5468926140016492e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.664364880611104e-06
    average_torso_yaw_rad: 3.49588511126448e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.33797204685557e-11
    touchdown_foot_height_m: 3.941194592904651e-12
    impact_velocity_xy_mps: 4.522798802142347e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.325873406851315e-14
  worst_violation: 9.664364880611104e-06
  forward_simulation:
    pelvis_deviation_m: 1.6275227880077227e-05
    swing_foot_deviation_m: 0.0001344648938200056
    forward_sim_deviation_m: 0.0001344648938200056
    integrator_steps: 100
  forward_sim_deviation_m: 0.0001344648938200056
  periodicity_residual: 1.6693743054574384e-08
  dynamics_residual_N: 0.17337758891869015
  pair:
    periodicity_a_to_b: 1.6693743054574384e-08
    periodicity_b_to_a: 1.4858563934794233e-08
    average_sagittal_velocity_mps: 1.3877787807814457e-16
    average_lateral_velocity_mps: -0.30000000000000004
    average_sagittal_velocity_error_mps: 1.3877787807814457e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_p0_30_h_p0_05
step_cost:
  total: 4252.334569492832
  torque: 4138.894171823434
  posture: 113.44039766939885
problem_key: ff880237672ded23
