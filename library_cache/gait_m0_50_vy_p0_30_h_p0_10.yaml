problem:
  speed_mps: -0.5
  lateral_speed_mps: 0.3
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
iterations: 32
solve_time_s: 6.807277175998024
dynamics_time_s: 1.5573287880251883
cost:
  total: 4690.931564889626
  torque: 4535.58315200582
  posture: 155.34841288380687
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0463256444603886e-07
    stance_foot_height_m: 1.0462644980252511e-07
    rod_closure_m: 1.450737308061889e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.770080366774261e-08
    average_torso_yaw_rad: 3.2105237545690304e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.248400113362528e-12
    touchdown_foot_height_m: 6.48398001956707e-13
    impact_velocity_xy_mps: 1.7320441847261392e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.3322676295501878e-15
  worst_violation: 3.2105237545690304e-07
  forward_simulation:
    pelvis_deviation_m: 1.5835556216491887e-07
    swing_foot_deviation_m: 3.599235829583016e-06
    forward_sim_deviation_m: 3.599235829583016e-06
    integrator_steps: 114
  forward_sim_deviation_m: 3.599235829583016e-06
  periodicity_residual: 3.8680016967163056e-09
  dynamics_residual_N: 0.08064760989174857
  pair:
    periodicity_a_to_b: 3.774569323766741e-09
    periodicity_b_to_a: 3.8680016967163056e-09
    average_sagittal_velocity_mps: -0.49999999999999833
    average_lateral_velocity_mps: 0.3000000000000004
    average_sagittal_velocity_error_mps: 1.6653345369377348e-15
    average_lateral_velocity_error_mps: 3.885780586188048e-16
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_m0_30_h_p0_10
step_cost:
  total: 4771.2002174997415
  torque: 4607.472527456613
  posture: 163.727690043129
problem_key: 04b7ce2159259e24
