problem:
  speed_mps: -0.6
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
iterations: 14
solve_time_s: 8.890669361993787
dynamics_time_s: 2.4734662280243356
cost:
  total: 4252.2904532159155
  torque: 4108.648338080024
  posture: 143.64211513589254
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.3050781187278213e-06
    stance_foot_height_m: 1.1492014595007594e-06
    rod_closure_m: 2.2093937790401696e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.134662858632258e-05
    average_torso_yaw_rad: 4.5119018000699604e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.63484503658486e-13
    touchdown_foot_height_m: 8.061953882254613e-13
    impact_velocity_xy_mps: 7.630781423406674e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.1094237467877974e-13
  worst_violation: 1.134662858632258e-05
  forward_simulation:
    pelvis_deviation_m: 1.3598149577269662e-05
    swing_foot_deviation_m: 0.00014873646253897577
    forward_sim_deviation_m: 0.00014873646253897577
    integrator_steps: 102
  forward_sim_deviation_m: 0.00014873646253897577
  periodicity_residual: 1.4122989733245106e-07
  dynamics_residual_N: 0.380301345710766
  pair:
    periodicity_a_to_b: 2.503402019016221e-08
    periodicity_b_to_a: 1.4122989733245106e-07
    average_sagittal_velocity_mps: -0.6000000000000002
    average_lateral_velocity_mps: -0.19999999999999998
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_p0_20_h_p0_05
step_cost:
  total: 4198.672156062164
  torque: 4058.7573588398413
  posture: 139.91479722232225
problem_key: d5a2443805cdabe0
