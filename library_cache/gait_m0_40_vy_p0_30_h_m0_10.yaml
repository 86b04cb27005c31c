problem:
  speed_mps: -0.4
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
iterations: 16
solve_time_s: 6.929957938998996
dynamics_time_s: 2.0020609029743355
cost:
  total: 4429.50786346775
  torque: 4316.9162641997955
  posture: 112.59159926795527
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7598337570395861e-06
    stance_foot_height_m: 1.741097576446471e-06
    rod_closure_m: 1.155028295229954e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.156088923685087e-06
    average_torso_yaw_rad: 2.8089924696277253e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.790941797106995e-13
    touchdown_foot_height_m: 1.4137302439820587e-13
    impact_velocity_xy_mps: 1.074007549561884e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.596323321948148e-13
  worst_violation: 8.156088923685087e-06
  forward_simulation:
    pelvis_deviation_m: 7.650166670550762e-06
    swing_foot_deviation_m: 8.009187594544365e-05
    forward_sim_deviation_m: 8.009187594544365e-05
    integrator_steps: 99
  forward_sim_deviation_m: 8.009187594544365e-05
  periodicity_residual: 4.0402647838444494e-08
  dynamics_residual_N: 0.14040859731057154
  pair:
    periodicity_a_to_b: 2.2943797306496094e-08
    periodicity_b_to_a: 4.0402647838444494e-08
    average_sagittal_velocity_mps: -0.40000000000000024
    average_lateral_velocity_mps: 0.29999999999999954
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 4.440892098500626e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_m0_30_h_m0_10
step_cost:
  total: 4320.116331423213
  torque: 4210.796412863712
  posture: 109.31991855950041
problem_key: 478c6540c6dd03ef
