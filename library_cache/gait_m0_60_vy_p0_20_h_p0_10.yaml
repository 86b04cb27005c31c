problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.2
  step_height_m: 0.1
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
iterations: 1
solve_time_s: 3.522247804001381
dynamics_time_s: 0.6662428570198244
cost:
  total: 4682.485004467768
  torque: 4538.664236216835
  posture: 143.8207682509334
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.1575119732858417e-06
    stance_foot_height_m: 1.9038692027073534e-06
    rod_closure_m: 4.231595074344341e-10
    friction_cone_N: 4.0029779417999074e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4008579435570148e-05
    average_torso_yaw_rad: 4.648164304382708e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.092906749202378e-11
    touchdown_foot_height_m: 6.454198286931501e-12
    impact_velocity_xy_mps: 1.2228855081342083e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.884981308350689e-14
  worst_violation: 1.4008579435570148e-05
  forward_simulation:
    pelvis_deviation_m: 2.3349720614026468e-05
    swing_foot_deviation_m: 0.00025997428454606824
    forward_sim_deviation_m: 0.00025997428454606824
    integrator_steps: 101
  forward_sim_deviation_m: 0.00025997428454606824
  periodicity_residual: 1.6368991730963955e-06
  dynamics_residual_N: 0.3055582139426303
  pair:
    periodicity_a_to_b: 1.6368991730963955e-06
    periodicity_b_to_a: 2.497196982531591e-08
    average_sagittal_velocity_mps: -0.6
    average_lateral_velocity_mps: 0.19999999999999998
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_20_h_p0_10
step_cost:
  total: 4742.203357849816
  torque: 4593.437088754894
  posture: 148.76626909492214
problem_key: 819c4873df44fc0b
