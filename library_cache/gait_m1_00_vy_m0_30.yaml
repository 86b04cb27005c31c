problem:
  speed_mps: -1.0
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
iterations: 19
solve_time_s: 9.468200725998031
dynamics_time_s: 2.9806676100124605
cost:
  total: 4121.668197094669
  torque: 3951.8387422416126
  posture: 169.82945485305595
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0901213735186053e-06
    stance_foot_height_m: 1.3352710274694424e-06
    rod_closure_m: 1.6773926692081886e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0253550174781375e-05
    average_torso_yaw_rad: 2.2004580563488724e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.582768135848453e-11
    touchdown_foot_height_m: 6.87551404698894e-12
    impact_velocity_xy_mps: 6.229926297063315e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.7594148360444706e-11
  worst_violation: 1.0253550174781375e-05
  forward_simulation:
    pelvis_deviation_m: 1.3107389531229834e-05
    swing_foot_deviation_m: 0.00015551710030301013
    forward_sim_deviation_m: 0.00015551710030301013
    integrator_steps: 103
  forward_sim_deviation_m: 0.00015551710030301013
  periodicity_residual: 2.971600827905707e-07
  dynamics_residual_N: 0.4564345787538997
  pair:
    periodicity_a_to_b: 2.5059213537570457e-08
    periodicity_b_to_a: 2.971600827905707e-07
    average_sagittal_velocity_mps: -0.9999999999999994
    average_lateral_velocity_mps: -0.3000000000000001
    average_sagittal_velocity_error_mps: 5.551115123125783e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_30
step_cost:
  total: 4094.6377803681394
  torque: 3928.97979353801
  posture: 165.65798683012912
problem_key: 23b6b39c1cf1ae94
