problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.1
  step_height_m: 0.1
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
iterations: 16
solve_time_s: 7.233799569003168
dynamics_time_s: 1.9781804609810933
cost:
  total: 4581.535295317673
  torque: 4501.962600078539
  posture: 79.57269523913529
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.854238365413325e-08
    stance_foot_height_m: 8.854046193440546e-08
    rod_closure_m: 1.1004075428644455e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.136346425508258e-08
    average_torso_yaw_rad: 3.29586676441724e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.255284141812471e-11
    touchdown_foot_height_m: 4.017133847789012e-12
    impact_velocity_xy_mps: 1.6119201026038033e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.1086244689504383e-15
  worst_violation: 3.29586676441724e-07
  forward_simulation:
    pelvis_deviation_m: 1.1426688298101614e-07
    swing_foot_deviation_m: 2.7293697924677902e-06
    forward_sim_deviation_m: 2.7293697924677902e-06
    integrator_steps: 114
  forward_sim_deviation_m: 2.7293697924677902e-06
  periodicity_residual: 3.8691156944992144e-09
  dynamics_residual_N: 0.0698114814543942
  pair:
    periodicity_a_to_b: 3.833536155184447e-09
    periodicity_b_to_a: 3.8691156944992144e-09
    average_sagittal_velocity_mps: -0.2000000000000001
    average_lateral_velocity_mps: -0.09999999999999999
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_20_vy_p0_10_h_p0_10
step_cost:
  total: 4547.513508977081
  torque: 4468.379642213696
  posture: 79.13386676338534
problem_key: c70a37c86b358271
