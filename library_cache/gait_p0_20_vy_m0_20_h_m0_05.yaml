problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.2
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
iterations: 8
solve_time_s: 3.9634950350009603
dynamics_time_s: 1.0732961490211892
cost:
  total: 4161.366007113174
  torque: 4079.700797546532
  posture: 81.66520956664165
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.969066629902485e-06
    stance_foot_height_m: 6.141785400745614e-07
    rod_closure_m: 1.164129903585831e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.193411638524977e-06
    average_torso_yaw_rad: 2.253308060662883e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.0480574376328265e-10
    touchdown_foot_height_m: 2.923991604397713e-11
    impact_velocity_xy_mps: 4.110985076660745e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.2158720131292284e-12
  worst_violation: 9.193411638524977e-06
  forward_simulation:
    pelvis_deviation_m: 9.792146345791272e-06
    swing_foot_deviation_m: 8.963766013620343e-05
    forward_sim_deviation_m: 8.963766013620343e-05
    integrator_steps: 99
  forward_sim_deviation_m: 8.963766013620343e-05
  periodicity_residual: 2.0384374188608945e-08
  dynamics_residual_N: 0.20603200627585672
  pair:
    periodicity_a_to_b: 2.0384374188608945e-08
    periodicity_b_to_a: 1.567643836963839e-08
    average_sagittal_velocity_mps: 0.20000000000000115
    average_lateral_velocity_mps: -0.19999999999999982
    average_sagittal_velocity_error_mps: 1.1379786002407855e-15
    average_lateral_velocity_error_mps: 1.942890293094024e-16
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_20_h_m0_05
step_cost:
  total: 4247.032478633933
  torque: 4163.664368097269
  posture: 83.36811053666396
problem_key: b3d795d01efae7ce
