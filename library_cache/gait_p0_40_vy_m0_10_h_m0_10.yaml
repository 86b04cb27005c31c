problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.1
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
iterations: 18
solve_time_s: 5.203098763995513
dynamics_time_s: 1.2148070440089214
cost:
  total: 4369.18002756685
  torque: 4251.96957190533
  posture: 117.21045566152068
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.778364257195804e-08
    stance_foot_height_m: 9.363820595992278e-08
    rod_closure_m: 7.642819710440563e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.110110642920289e-07
    average_torso_yaw_rad: 2.4437108452892917e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.544534439756607e-13
    touchdown_foot_height_m: 4.3057224452525134e-13
    impact_velocity_xy_mps: 8.588059950687121e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.7985612998927536e-14
  worst_violation: 2.4437108452892917e-07
  forward_simulation:
    pelvis_deviation_m: 1.602070226227136e-07
    swing_foot_deviation_m: 1.8524252501662744e-06
    forward_sim_deviation_m: 1.8524252501662744e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.8524252501662744e-06
  periodicity_residual: 4.249462448591146e-09
  dynamics_residual_N: 0.0775135534564182
  pair:
    periodicity_a_to_b: 4.249462448591146e-09
    periodicity_b_to_a: 4.215630955428651e-09
    average_sagittal_velocity_mps: 0.40000000000000024
    average_lateral_velocity_mps: -0.10000000000000005
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 4.163336342344337e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_p0_10_h_m0_10
step_cost:
  total: 4406.386019918937
  torque: 4285.752633453227
  posture: 120.63338646571012
problem_key: abb0da8a0559a835
