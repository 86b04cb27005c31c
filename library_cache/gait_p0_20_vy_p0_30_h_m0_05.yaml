problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.3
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
iterations: 13
solve_time_s: 4.567832355001883
dynamics_time_s: 1.537485098990146
cost:
  total: 4297.420532006772
  torque: 4187.019882976216
  posture: 110.40064903055693
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.5016600236636997e-06
    stance_foot_height_m: 9.799541661054123e-07
    rod_closure_m: 1.0630318847404396e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.0434015009091545e-06
    average_torso_yaw_rad: 2.521279962803061e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.181214643917519e-10
    touchdown_foot_height_m: 2.9503358089932874e-11
    impact_velocity_xy_mps: 1.2983281116873968e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.4078516958070395e-12
  worst_violation: 7.0434015009091545e-06
  forward_simulation:
    pelvis_deviation_m: 7.08182172483251e-06
    swing_foot_deviation_m: 6.55781340843992e-05
    forward_sim_deviation_m: 6.55781340843992e-05
    integrator_steps: 100
  forward_sim_deviation_m: 6.55781340843992e-05
  periodicity_residual: 2.1457845389427632e-08
  dynamics_residual_N: 0.19000531942555554
  pair:
    periodicity_a_to_b: 1.4872957532219289e-08
    periodicity_b_to_a: 2.1457845389427632e-08
    average_sagittal_velocity_mps: 0.20000000000000062
    average_lateral_velocity_mps: 0.3000000000000001
    average_sagittal_velocity_error_mps: 6.106226635438361e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_m0_30_h_m0_05
step_cost:
  total: 4138.899863908784
  torque: 4030.496746344517
  posture: 108.40311756426743
problem_key: 41c6a2e31fda7005
