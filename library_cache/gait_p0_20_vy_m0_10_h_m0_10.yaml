problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.1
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
iterations: 11
solve_time_s: 2.683501179999439
dynamics_time_s: 0.7208245969741256
cost:
  total: 4360.191742873575
  torque: 4282.200967378503
  posture: 77.99077549507251
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.1078713851606654e-06
    stance_foot_height_m: 1.0819546083853937e-06
    rod_closure_m: 9.949052692803662e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.545894324529498e-06
    average_torso_yaw_rad: 2.122758275126931e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.085986916079929e-11
    touchdown_foot_height_m: 1.0936668237704339e-12
    impact_velocity_xy_mps: 3.9873876769846994e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.659739592076221e-15
  worst_violation: 9.545894324529498e-06
  forward_simulation:
    pelvis_deviation_m: 8.179256357242615e-06
    swing_foot_deviation_m: 6.562554814252387e-05
    forward_sim_deviation_m: 6.562554814252387e-05
    integrator_steps: 100
  forward_sim_deviation_m: 6.562554814252387e-05
  periodicity_residual: 1.8649381761104422e-08
  dynamics_residual_N: 0.20501938557679367
  pair:
    periodicity_a_to_b: 1.8649381761104422e-08
    periodicity_b_to_a: 1.6409095526803696e-08
    average_sagittal_velocity_mps: 0.20000000000000007
    average_lateral_velocity_mps: -0.09999999999999999
    average_sagittal_velocity_error_mps: 5.551115123125783e-17
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_20_vy_p0_10_h_m0_10
step_cost:
  total: 4393.588845549118
  torque: 4314.588936940503
  posture: 78.99990860861462
problem_key: 68b80e5e1efeecb1
