problem:
  speed_mps: -0.8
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
solve_time_s: 12.783518392003316
dynamics_time_s: 3.195935226001893
cost:
  total: 4402.136325442712
  torque: 4255.8895148361
  posture: 146.24681060661254
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.6406372822390667e-06
    stance_foot_height_m: 2.5300829387189805e-06
    rod_closure_m: 1.5822565480050343e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.858051602286942e-06
    average_torso_yaw_rad: 4.581795163454208e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.802794013648264e-12
    touchdown_foot_height_m: 1.0589029653118587e-12
    impact_velocity_xy_mps: 3.8321082418413255e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.105427357601002e-15
  worst_violation: 9.858051602286942e-06
  forward_simulation:
    pelvis_deviation_m: 1.1338318709413723e-05
    swing_foot_deviation_m: 0.00012607939634177808
    forward_sim_deviation_m: 0.00012607939634177808
    integrator_steps: 99
  forward_sim_deviation_m: 0.00012607939634177808
  periodicity_residual: 5.638546585196025e-08
  dynamics_residual_N: 0.3538157199857501
  pair:
    periodicity_a_to_b: 2.632767592825047e-08
    periodicity_b_to_a: 5.638546585196025e-08
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: -0.09999999999999998
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_80_vy_p0_10_h_m0_10
step_cost:
  total: 4413.989322314915
  torque: 4268.041789430681
  posture: 145.9475328842336
problem_key: fc174feaf4e299af
