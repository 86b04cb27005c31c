problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.1
  step_height_m: -0.05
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
iterations: 17
solve_time_s: 11.551435023997328
dynamics_time_s: 2.7861834130162606
cost:
  total: 3978.9172820935173
  torque: 3867.206644762222
  posture: 111.7106373312956
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.856036031763438e-08
    stance_foot_height_m: 9.092957974771165e-08
    rod_closure_m: 4.775102535603537e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1610184422917316e-07
    average_torso_yaw_rad: 2.9404034739254894e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.888512163690589e-12
    touchdown_foot_height_m: 9.970566039463336e-13
    impact_velocity_xy_mps: 1.2993043273235028e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.6754601018838e-13
  worst_violation: 2.9404034739254894e-07
  forward_simulation:
    pelvis_deviation_m: 1.2647715890809187e-07
    swing_foot_deviation_m: 1.5582808953557448e-06
    forward_sim_deviation_m: 1.5582808953557448e-06
    integrator_steps: 106
  forward_sim_deviation_m: 1.5582808953557448e-06
  periodicity_residual: 4.250273459571741e-09
  dynamics_residual_N: 0.05114727136029984
  pair:
    periodicity_a_to_b: 4.133103165271379e-09
    periodicity_b_to_a: 4.250273459571741e-09
    average_sagittal_velocity_mps: -0.40000000000000174
    average_lateral_velocity_mps: 0.09999999999999978
    average_sagittal_velocity_error_mps: 1.7208456881689926e-15
    average_lateral_velocity_error_mps: 2.220446049250313e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_m0_10_h_m0_05
step_cost:
  total: 3965.219543158503
  torque: 3852.0230209234196
  posture: 113.19652223508317
problem_key: 64443bc94567a3a2
