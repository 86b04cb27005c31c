problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.1
  step_height_m: 0.0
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
solve_time_s: 11.18688524600293
dynamics_time_s: 3.049852511023346
cost:
  total: 3861.0198185051986
  torque: 3731.430290963231
  posture: 129.58952754196736
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.084272249111563e-06
    stance_foot_height_m: 7.253039516763593e-07
    rod_closure_m: 1.1793976906204762e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.36666508455308e-06
    average_torso_yaw_rad: 5.034166114558421e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.0647150792748493e-11
    touchdown_foot_height_m: 8.855298438970038e-12
    impact_velocity_xy_mps: 4.778335505051245e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.6783463507863416e-11
  worst_violation: 9.36666508455308e-06
  forward_simulation:
    pelvis_deviation_m: 6.989410978928541e-06
    swing_foot_deviation_m: 3.272679459631285e-05
    forward_sim_deviation_m: 3.272679459631285e-05
    integrator_steps: 101
  forward_sim_deviation_m: 3.272679459631285e-05
  periodicity_residual: 2.5906419898191757e-08
  dynamics_residual_N: 0.3828217909694569
  pair:
    periodicity_a_to_b: 2.2105361319191275e-08
    periodicity_b_to_a: 2.5906419898191757e-08
    average_sagittal_velocity_mps: 0.5999999999999922
    average_lateral_velocity_mps: 0.09999999999999847
    average_sagittal_velocity_error_mps: 7.771561172376096e-15
    average_lateral_velocity_error_mps: 1.5404344466674047e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_60_vy_m0_10
step_cost:
  total: 3858.193367968509
  torque: 3730.598665610804
  posture: 127.59470235770482
problem_key: 4caebd2d5384c2c0
