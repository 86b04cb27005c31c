problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.1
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
iterations: 14
solve_time_s: 14.9837730069994
dynamics_time_s: 4.783761272956326
cost:
  total: 4037.578349484712
  torque: 3901.1130245900795
  posture: 136.46532489463243
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.4642981745818795e-06
    stance_foot_height_m: 1.4643038203920877e-06
    rod_closure_m: 1.2637535462545202e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0641370267851258e-05
    average_torso_yaw_rad: 4.5913902916943326e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0706150181052587e-10
    touchdown_foot_height_m: 9.60853618892088e-12
    impact_velocity_xy_mps: 1.7741452577879624e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.877342891200897e-12
  worst_violation: 1.0641370267851258e-05
  forward_simulation:
    pelvis_deviation_m: 1.0297863942995906e-05
    swing_foot_deviation_m: 0.00012021288684953525
    forward_sim_deviation_m: 0.00012021288684953525
    integrator_steps: 100
  forward_sim_deviation_m: 0.00012021288684953525
  periodicity_residual: 3.7274067193893146e-08
  dynamics_residual_N: 0.2645204465952009
  pair:
    periodicity_a_to_b: 3.7274067193893146e-08
    periodicity_b_to_a: 2.3858914927066266e-08
    average_sagittal_velocity_mps: -0.6000000000000013
    average_lateral_velocity_mps: 0.09999999999999525
    average_sagittal_velocity_error_mps: 1.3322676295501878e-15
    average_lateral_velocity_error_mps: 4.760081218080359e-15
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_m0_10_h_m0_05
step_cost:
  total: 4025.285801087381
  torque: 3888.324367571284
  posture: 136.96143351609706
problem_key: d3334d46556d67c0
