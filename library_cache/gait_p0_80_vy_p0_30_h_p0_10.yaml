problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.3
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
solve_time_s: 10.914448322997487
dynamics_time_s: 3.047067316962057
cost:
  total: 4966.853211760196
  torque: 4786.160288098361
  posture: 180.69292366183612
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.837139845835891e-06
    stance_foot_height_m: 1.964645385064967e-06
    rod_closure_m: 3.2217151169078306e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2264697840757061e-05
    average_torso_yaw_rad: 5.99672676795341e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.435324483172194e-12
    touchdown_foot_height_m: 5.156985949383852e-13
    impact_velocity_xy_mps: 6.384863774841487e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.439293542825908e-15
  worst_violation: 1.2264697840757061e-05
  forward_simulation:
    pelvis_deviation_m: 1.2902142762405687e-05
    swing_foot_deviation_m: 4.106536317349711e-05
    forward_sim_deviation_m: 4.106536317349711e-05
    integrator_steps: 102
  forward_sim_deviation_m: 4.106536317349711e-05
  periodicity_residual: 2.2986954117953928e-08
  dynamics_residual_N: 0.5341976278348568
  pair:
    periodicity_a_to_b: 1.7686583309028947e-08
    periodicity_b_to_a: 2.2986954117953928e-08
    average_sagittal_velocity_mps: 0.8000000000000004
    average_lateral_velocity_mps: 0.2999999999999999
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_m0_30_h_p0_10
step_cost:
  total: 5012.374988098144
  torque: 4835.454772018692
  posture: 176.9202160794525
problem_key: ad6df4e0af1ea4a3
