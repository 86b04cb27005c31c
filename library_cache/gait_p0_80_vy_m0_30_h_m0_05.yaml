problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.3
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
iterations: 13
solve_time_s: 7.039114475999668
dynamics_time_s: 2.0580598110318533
cost:
  total: 4388.815944657741
  torque: 4215.092413135325
  posture: 173.72353152241607
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.0240383532137427e-06
    stance_foot_height_m: 1.049029359483089e-06
    rod_closure_m: 1.4884371513090855e-10
    friction_cone_N: 8.98468974711151e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.762087462114414e-06
    average_torso_yaw_rad: 4.890294324523536e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.134106593915508e-11
    touchdown_foot_height_m: 5.717856743636673e-12
    impact_velocity_xy_mps: 2.594813253153916e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2212453270876722e-14
  worst_violation: 9.762087462114414e-06
  forward_simulation:
    pelvis_deviation_m: 8.772751199356822e-06
    swing_foot_deviation_m: 7.015594755355245e-05
    forward_sim_deviation_m: 7.015594755355245e-05
    integrator_steps: 102
  forward_sim_deviation_m: 7.015594755355245e-05
  periodicity_residual: 3.593766373377605e-08
  dynamics_residual_N: 0.5387963451914501
  pair:
    periodicity_a_to_b: 3.593766373377605e-08
    periodicity_b_to_a: 2.121210274097507e-08
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: -0.29999999999999993
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_p0_30_h_m0_05
step_cost:
  total: 4476.631907006415
  torque: 4295.282116081519
  posture: 181.3497909248956
problem_key: aafcda07eba08b2e
