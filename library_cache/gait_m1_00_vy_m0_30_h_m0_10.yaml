problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.3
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
iterations: 18
solve_time_s: 9.345850502999383
dynamics_time_s: 3.0792422969752806
cost:
  total: 4620.485858849705
  torque: 4432.623243436099
  posture: 187.86261541360602
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.711111985340131e-06
    stance_foot_height_m: 2.2430588591804135e-06
    rod_closure_m: 2.1224400015285028e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.096164119902218e-05
    average_torso_yaw_rad: 1.7859190148657514e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.576835839896873e-12
    touchdown_foot_height_m: 1.1056155990729621e-12
    impact_velocity_xy_mps: 2.69428923616033e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.3009150968155154e-12
  worst_violation: 1.096164119902218e-05
  forward_simulation:
    pelvis_deviation_m: 1.4770481395169957e-05
    swing_foot_deviation_m: 0.0001303969032159276
    forward_sim_deviation_m: 0.0001303969032159276
    integrator_steps: 99
  forward_sim_deviation_m: 0.0001303969032159276
  periodicity_residual: 2.078653874915126e-06
  dynamics_residual_N: 0.3344137859118135
  pair:
    periodicity_a_to_b: 2.4550410371304565e-08
    periodicity_b_to_a: 2.078653874915126e-06
    average_sagittal_velocity_mps: -1.0000000000000004
    average_lateral_velocity_mps: -0.30000000000000066
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 6.661338147750939e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_30_h_m0_10
step_cost:
  total: 4664.166600291777
  torque: 4476.251248534357
  posture: 187.91535175742086
problem_key: ad442ba666d10867
