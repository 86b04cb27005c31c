problem:
  speed_mps: -0.5
  lateral_speed_mps: 0.2
  step_height_m: 0.0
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
iterations: 24
solve_time_s: 5.396416855997813
dynamics_time_s: 1.175635502084333
cost:
  total: 3755.9396161194727
  torque: 3618.525172185781
  posture: 137.41444393369162
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1114978834547706e-07
    stance_foot_height_m: 6.883958286740821e-08
    rod_closure_m: 3.460176589697994e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.947265485646972e-08
    average_torso_yaw_rad: 3.3472294070583525e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.406598375655423e-12
    touchdown_foot_height_m: 5.169614736288963e-13
    impact_velocity_xy_mps: 8.798947681576408e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.6697754290362354e-13
  worst_violation: 3.3472294070583525e-07
  forward_simulation:
    pelvis_deviation_m: 5.053353754622913e-08
    swing_foot_deviation_m: 2.087195997339902e-06
    forward_sim_deviation_m: 2.087195997339902e-06
    integrator_steps: 108
  forward_sim_deviation_m: 2.087195997339902e-06
  periodicity_residual: 4.302745437723132e-09
  dynamics_residual_N: 0.06983062714176569
  pair:
    periodicity_a_to_b: 4.0644243526344326e-09
    periodicity_b_to_a: 4.302745437723132e-09
    average_sagittal_velocity_mps: -0.5000000000000002
    average_lateral_velocity_mps: 0.19999999999999957
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 4.440892098500626e-16
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_m0_20
step_cost:
  total: 3786.2486219081998
  torque: 3645.35581330872
  posture: 140.89280859947976
problem_key: 164dec9551d8b1c4
