problem:
  speed_mps: 0.5
  lateral_speed_mps: 0.3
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
iterations: 12
solve_time_s: 3.148562596004922
dynamics_time_s: 0.8880065580451628
cost:
  total: 4516.449301428353
  torque: 4360.98610692522
  posture: 155.46319450313194
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.382252392551525e-06
    stance_foot_height_m: 1.2150028375554345e-06
    rod_closure_m: 1.593527532151029e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2483942927695633e-05
    average_torso_yaw_rad: 2.8461049177575665e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.3385816321894936e-11
    touchdown_foot_height_m: 5.540609637755267e-12
    impact_velocity_xy_mps: 2.731971177061254e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.227684703370869e-11
  worst_violation: 1.2483942927695633e-05
  forward_simulation:
    pelvis_deviation_m: 8.825488135746702e-06
    swing_foot_deviation_m: 0.0002205849716582755
    forward_sim_deviation_m: 0.0002205849716582755
    integrator_steps: 99
  forward_sim_deviation_m: 0.0002205849716582755
  periodicity_residual: 3.764296585551108e-08
  dynamics_residual_N: 0.5474889946579111
  pair:
    periodicity_a_to_b: 1.8406731139286592e-08
    periodicity_b_to_a: 3.764296585551108e-08
    average_sagittal_velocity_mps: 0.5000000000000275
    average_lateral_velocity_mps: 0.29999999999999444
    average_sagittal_velocity_error_mps: 2.7533531010703882e-14
    average_lateral_velocity_error_mps: 5.551115123125783e-15
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_m0_30_h_m0_10
step_cost:
  total: 4433.188262075497
  torque: 4286.709260046414
  posture: 146.47900202908266
problem_key: ec3e48f6c27cdb7a
