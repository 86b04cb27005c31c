problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.2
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
iterations: 14
solve_time_s: 3.7601400619969354
dynamics_time_s: 0.9512831409956561
cost:
  total: 5074.086285892035
  torque: 4903.427165994781
  posture: 170.65911989725402
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.296198132230697e-07
    stance_foot_height_m: 1.2961975237590906e-07
    rod_closure_m: 1.4576984064262888e-10
    friction_cone_N: 3.2121738978139172e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5530150769169855e-07
    average_torso_yaw_rad: 5.68041712991187e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.1363221438804146e-12
    touchdown_foot_height_m: 6.210171266118891e-13
    impact_velocity_xy_mps: 9.43997484348369e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.661338147750939e-16
  worst_violation: 5.68041712991187e-07
  forward_simulation:
    pelvis_deviation_m: 4.904046013428681e-07
    swing_foot_deviation_m: 8.150122372583702e-06
    forward_sim_deviation_m: 8.150122372583702e-06
    integrator_steps: 105
  forward_sim_deviation_m: 8.150122372583702e-06
  periodicity_residual: 3.744719201392854e-09
  dynamics_residual_N: 0.1466570628517161
  pair:
    periodicity_a_to_b: 3.349185373480168e-09
    periodicity_b_to_a: 3.744719201392854e-09
    average_sagittal_velocity_mps: 1.0
    average_lateral_velocity_mps: -0.2000000000000001
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_20_h_p0_10
step_cost:
  total: 5050.671589188445
  torque: 4876.739981544659
  posture: 173.93160764378595
problem_key: c513c79712f33bb5
