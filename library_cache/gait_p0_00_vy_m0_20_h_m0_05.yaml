problem:
  speed_mps: 0.0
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
solve_time_s: 4.148742919001961
dynamics_time_s: 1.0898937190140714
cost:
  total: 4155.542731893327
  torque: 4074.1721495604493
  posture: 81.37058233287775
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.3141005207210084e-06
    stance_foot_height_m: 6.275384103124337e-07
    rod_closure_m: 1.1275635980467769e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.881370031616293e-06
    average_torso_yaw_rad: 2.5294741056960295e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.0432415355420517e-10
    touchdown_foot_height_m: 2.8093728732248024e-11
    impact_velocity_xy_mps: 2.4194146686085105e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.042455176682779e-12
  worst_violation: 8.881370031616293e-06
  forward_simulation:
    pelvis_deviation_m: 1.0386143929729705e-05
    swing_foot_deviation_m: 0.00010370783512960036
    forward_sim_deviation_m: 0.00010370783512960036
    integrator_steps: 99
  forward_sim_deviation_m: 0.00010370783512960036
  periodicity_residual: 1.7542516717039547e-08
  dynamics_residual_N: 0.10595301186489792
  pair:
    periodicity_a_to_b: 1.7542516717039547e-08
    periodicity_b_to_a: 1.4147429394650857e-08
    average_sagittal_velocity_mps: 2.42861286636753e-16
    average_lateral_velocity_mps: -0.20000000000000034
    average_sagittal_velocity_error_mps: 2.42861286636753e-16
    average_lateral_velocity_error_mps: 3.3306690738754696e-16
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_p0_20_h_m0_05
step_cost:
  total: 4247.695055184848
  torque: 4164.362758893669
  posture: 83.33229629117851
problem_key: 42bd4cdd0819f44c
