problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.2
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
iterations: 12
solve_time_s: 6.2441251869968255
dynamics_time_s: 1.8786863549466943
cost:
  total: 4661.241077309569
  torque: 4501.333938353454
  posture: 159.90713895611498
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.14004243787136e-06
    stance_foot_height_m: 1.6618729050885128e-06
    rod_closure_m: 2.4695878675373706e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1273682737707154e-05
    average_torso_yaw_rad: 6.506150340744934e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.460426674117372e-11
    touchdown_foot_height_m: 2.6804877761854584e-12
    impact_velocity_xy_mps: 1.6071144415263916e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.432809592140984e-13
  worst_violation: 1.1273682737707154e-05
  forward_simulation:
    pelvis_deviation_m: 1.0887382537287966e-05
    swing_foot_deviation_m: 3.6533216985474053e-05
    forward_sim_deviation_m: 3.6533216985474053e-05
    integrator_steps: 102
  forward_sim_deviation_m: 3.6533216985474053e-05
  periodicity_residual: 2.7746983821685944e-08
  dynamics_residual_N: 0.6661220787167181
  pair:
    periodicity_a_to_b: 2.1397073890483398e-08
    periodicity_b_to_a: 2.7746983821685944e-08
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: 0.20000000000000007
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_20_h_p0_05
step_cost:
  total: 4683.424681275956
  torque: 4526.8536113317
  posture: 156.57106994425496
problem_key: 56f1c88c163321e0
