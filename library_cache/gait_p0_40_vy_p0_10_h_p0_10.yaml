problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.1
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
iterations: 16
solve_time_s: 4.812036559000262
dynamics_time_s: 1.1270388760603964
cost:
  total: 4623.952921708862
  torque: 4502.052803178152
  posture: 121.9001185307095
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.388520325801279e-07
    stance_foot_height_m: 7.99473364523906e-08
    rod_closure_m: 1.431686991182346e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.9270344546971505e-07
    average_torso_yaw_rad: 3.4053258880697296e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.9359090932435054e-13
    touchdown_foot_height_m: 2.0701496072916825e-13
    impact_velocity_xy_mps: 1.5474986743424513e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.7141843500212417e-13
  worst_violation: 3.4053258880697296e-07
  forward_simulation:
    pelvis_deviation_m: 8.089118968430618e-07
    swing_foot_deviation_m: 1.3377166346841298e-05
    forward_sim_deviation_m: 1.3377166346841298e-05
    integrator_steps: 103
  forward_sim_deviation_m: 1.3377166346841298e-05
  periodicity_residual: 3.6980791762175613e-09
  dynamics_residual_N: 0.10369015218072697
  pair:
    periodicity_a_to_b: 3.6980791762175613e-09
    periodicity_b_to_a: 3.578045415508768e-09
    average_sagittal_velocity_mps: 0.4000000000000004
    average_lateral_velocity_mps: 0.10000000000000005
    average_sagittal_velocity_error_mps: 3.885780586188048e-16
    average_lateral_velocity_error_mps: 4.163336342344337e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_m0_10_h_p0_10
step_cost:
  total: 4637.484267279445
  torque: 4518.149524794411
  posture: 119.33474248503381
problem_key: d160e461d1f34ebd
