problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.2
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
iterations: 15
solve_time_s: 8.69007566000073
dynamics_time_s: 2.4430418700139853
cost:
  total: 4668.952086674308
  torque: 4522.659110658373
  posture: 146.29297601593493
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3281826631572624e-07
    stance_foot_height_m: 1.0931943137532096e-07
    rod_closure_m: 1.3996404035765408e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.12408860518764e-07
    average_torso_yaw_rad: 4.5813730202147896e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2028416671829864e-12
    touchdown_foot_height_m: 2.3678281557693026e-13
    impact_velocity_xy_mps: 1.1205139680697807e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-15
  worst_violation: 4.5813730202147896e-07
  forward_simulation:
    pelvis_deviation_m: 1.7143311107230202e-07
    swing_foot_deviation_m: 3.534114102086079e-06
    forward_sim_deviation_m: 3.534114102086079e-06
    integrator_steps: 113
  forward_sim_deviation_m: 3.534114102086079e-06
  periodicity_residual: 3.768348522115161e-09
  dynamics_residual_N: 0.09748785368703494
  pair:
    periodicity_a_to_b: 3.6556112581465072e-09
    periodicity_b_to_a: 3.768348522115161e-09
    average_sagittal_velocity_mps: -0.5999999999999998
    average_lateral_velocity_mps: 0.2000000000000001
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_20_h_p0_10
step_cost:
  total: 4728.449792269087
  torque: 4576.394746555214
  posture: 152.0550457138733
problem_key: 0d8e7bc5ee2091a9
