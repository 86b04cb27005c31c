problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.2
  step_height_m: -0.1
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
solve_time_s: 4.015525164999417
dynamics_time_s: 0.9923297859786544
cost:
  total: 4500.544954315229
  torque: 4347.3159966126
  posture: 153.22895770262818
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2285451013449578e-07
    stance_foot_height_m: 1.0162850994088757e-07
    rod_closure_m: 8.824119213102222e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.180162543875367e-07
    average_torso_yaw_rad: 3.3544471974319805e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.634523225536064e-13
    touchdown_foot_height_m: 5.673517211590706e-13
    impact_velocity_xy_mps: 7.447448907571541e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-16
  worst_violation: 3.3544471974319805e-07
  forward_simulation:
    pelvis_deviation_m: 2.599289002923124e-07
    swing_foot_deviation_m: 2.021524021007247e-06
    forward_sim_deviation_m: 2.021524021007247e-06
    integrator_steps: 108
  forward_sim_deviation_m: 2.021524021007247e-06
  periodicity_residual: 4.300102718346466e-09
  dynamics_residual_N: 0.10335526968405162
  pair:
    periodicity_a_to_b: 4.300102718346466e-09
    periodicity_b_to_a: 4.253019936228952e-09
    average_sagittal_velocity_mps: 0.6
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_20_h_m0_10
step_cost:
  total: 4557.723451566138
  torque: 4399.070303070589
  posture: 158.65314849554852
problem_key: d9a7b32f3c6639e2
