problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.3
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
iterations: 17
solve_time_s: 6.07916490000207
dynamics_time_s: 1.5276120760463527
cost:
  total: 4816.360505190098
  torque: 4642.901934145929
  posture: 173.45857104416945
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.709645000153026e-07
    stance_foot_height_m: 1.7096450044551403e-07
    rod_closure_m: 2.2266932742098788e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.128724956230203e-07
    average_torso_yaw_rad: 4.001842425580687e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.17197250558273e-13
    touchdown_foot_height_m: 1.0150214002635494e-13
    impact_velocity_xy_mps: 2.2352266847332214e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.661338147750939e-15
  worst_violation: 4.001842425580687e-07
  forward_simulation:
    pelvis_deviation_m: 5.842504487265384e-07
    swing_foot_deviation_m: 1.7974103832900697e-05
    forward_sim_deviation_m: 1.7974103832900697e-05
    integrator_steps: 104
  forward_sim_deviation_m: 1.7974103832900697e-05
  periodicity_residual: 3.747009813537261e-09
  dynamics_residual_N: 0.17832514983243186
  pair:
    periodicity_a_to_b: 3.747009813537261e-09
    periodicity_b_to_a: 3.371710022292973e-09
    average_sagittal_velocity_mps: 0.5999999999999998
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_m0_30_h_p0_10
step_cost:
  total: 4872.157893306191
  torque: 4701.395514805327
  posture: 170.76237850086355
problem_key: 89e12f2b7372be39
