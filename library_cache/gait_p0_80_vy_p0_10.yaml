problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.1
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
iterations: 10
solve_time_s: 7.120255474997975
dynamics_time_s: 1.8501640949980356
cost:
  total: 4010.482940182539
  torque: 3876.5064498389993
  posture: 133.97649034353998
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.3257262876941187e-06
    stance_foot_height_m: 9.438114492582583e-07
    rod_closure_m: 1.3110434959884287e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.412600613334082e-06
    average_torso_yaw_rad: 5.824726746512122e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.1559668868327738e-10
    touchdown_foot_height_m: 1.3307716040245055e-11
    impact_velocity_xy_mps: 6.119060813603028e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0553780072086738e-12
  worst_violation: 9.412600613334082e-06
  forward_simulation:
    pelvis_deviation_m: 7.604532574038308e-06
    swing_foot_deviation_m: 3.490297121658812e-05
    forward_sim_deviation_m: 3.490297121658812e-05
    integrator_steps: 101
  forward_sim_deviation_m: 3.490297121658812e-05
  periodicity_residual: 2.8125156870117962e-08
  dynamics_residual_N: 0.4946970890184339
  pair:
    periodicity_a_to_b: 2.341250793236327e-08
    periodicity_b_to_a: 2.8125156870117962e-08
    average_sagittal_velocity_mps: 0.8000000000000013
    average_lateral_velocity_mps: 0.09999999999999891
    average_sagittal_velocity_error_mps: 1.2212453270876722e-15
    average_lateral_velocity_error_mps: 1.096345236817342e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_80_vy_m0_10
step_cost:
  total: 4019.32959344985
  torque: 3886.8904571244566
  posture: 132.43913632539332
problem_key: 913d814ea8d2766f
