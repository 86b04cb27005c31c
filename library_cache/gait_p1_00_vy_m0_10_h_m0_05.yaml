problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.1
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
iterations: 10
solve_time_s: 4.963794922005036
dynamics_time_s: 1.3262694950171863
cost:
  total: 4478.445982509041
  torque: 4337.358736222455
  posture: 141.08724628658547
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.4581842179571822e-06
    stance_foot_height_m: 1.1542974477432577e-06
    rod_closure_m: 1.6853307638342585e-10
    friction_cone_N: 2.832476258536261e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0146623255965037e-05
    average_torso_yaw_rad: 5.561148383600393e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.7552883856973817e-10
    touchdown_foot_height_m: 2.9149418989682374e-11
    impact_velocity_xy_mps: 2.0229311281649842e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2037038032985947e-12
  worst_violation: 1.0146623255965037e-05
  forward_simulation:
    pelvis_deviation_m: 7.4095193850464024e-06
    swing_foot_deviation_m: 5.6544950159734827e-05
    forward_sim_deviation_m: 5.6544950159734827e-05
    integrator_steps: 102
  forward_sim_deviation_m: 5.6544950159734827e-05
  periodicity_residual: 3.1008755119188436e-08
  dynamics_residual_N: 0.5316298610769081
  pair:
    periodicity_a_to_b: 3.1008755119188436e-08
    periodicity_b_to_a: 2.667836396241796e-08
    average_sagittal_velocity_mps: 1.0000000000000004
    average_lateral_velocity_mps: -0.10000000000000009
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_p0_10_h_m0_05
step_cost:
  total: 4509.135060257311
  torque: 4365.345129441893
  posture: 143.7899308154184
problem_key: add9872db1a08814
