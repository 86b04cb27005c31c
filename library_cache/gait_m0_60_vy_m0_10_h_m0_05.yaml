problem:
  speed_mps: -0.6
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
iterations: 14
solve_time_s: 8.592557089003094
dynamics_time_s: 2.6436067659960827
cost:
  total: 4037.57834948397
  torque: 3901.113024619908
  posture: 136.46532486406193
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.236309093087141e-06
    stance_foot_height_m: 1.3409633740635307e-06
    rod_closure_m: 1.1516643194653398e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.637561021080038e-06
    average_torso_yaw_rad: 4.578291758292746e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.436246154765296e-11
    touchdown_foot_height_m: 6.491439330513771e-12
    impact_velocity_xy_mps: 8.903735387866263e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.5547563236850692e-12
  worst_violation: 8.637561021080038e-06
  forward_simulation:
    pelvis_deviation_m: 1.0656911530059032e-05
    swing_foot_deviation_m: 0.00011752271159485603
    forward_sim_deviation_m: 0.00011752271159485603
    integrator_steps: 100
  forward_sim_deviation_m: 0.00011752271159485603
  periodicity_residual: 3.727406835962732e-08
  dynamics_residual_N: 0.30896428909463225
  pair:
    periodicity_a_to_b: 2.385892522438482e-08
    periodicity_b_to_a: 3.727406835962732e-08
    average_sagittal_velocity_mps: -0.6000000000000012
    average_lateral_velocity_mps: -0.09999999999999525
    average_sagittal_velocity_error_mps: 1.2212453270876722e-15
    average_lateral_velocity_error_mps: 4.760081218080359e-15
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_p0_10_h_m0_05
step_cost:
  total: 4049.870897866624
  torque: 3913.901681635179
  posture: 135.969216231445
problem_key: 5f3dc3d2d2a5e395
