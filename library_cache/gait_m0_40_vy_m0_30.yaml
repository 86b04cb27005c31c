problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.3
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
solve_time_s: 10.214797706001264
dynamics_time_s: 2.8020209419555613
cost:
  total: 3864.7671301661926
  torque: 3765.8688735120677
  posture: 98.89825665412528
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.3664746841012274e-06
    stance_foot_height_m: 5.145195036068695e-07
    rod_closure_m: 1.336339927604513e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.459343109444334e-06
    average_torso_yaw_rad: 2.413395153231905e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.4967087238871037e-11
    touchdown_foot_height_m: 5.272733638594929e-12
    impact_velocity_xy_mps: 3.0095046246736423e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.123190925995004e-13
  worst_violation: 8.459343109444334e-06
  forward_simulation:
    pelvis_deviation_m: 1.1376773085997489e-05
    swing_foot_deviation_m: 0.00010805534873622911
    forward_sim_deviation_m: 0.00010805534873622911
    integrator_steps: 100
  forward_sim_deviation_m: 0.00010805534873622911
  periodicity_residual: 3.9512345784142866e-08
  dynamics_residual_N: 0.2054241987414258
  pair:
    periodicity_a_to_b: 3.9512345784142866e-08
    periodicity_b_to_a: 2.3065971022084852e-08
    average_sagittal_velocity_mps: -0.39999999999999963
    average_lateral_velocity_mps: -0.2999999999999993
    average_sagittal_velocity_error_mps: 3.885780586188048e-16
    average_lateral_velocity_error_mps: 6.661338147750939e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_30
step_cost:
  total: 3828.4087619531974
  torque: 3729.751707125188
  posture: 98.65705482800945
problem_key: 45585d53cd0a8f58
