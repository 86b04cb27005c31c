problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.3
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
solve_time_s: 8.886177643995325
dynamics_time_s: 2.484939573056181
cost:
  total: 4388.815944656986
  torque: 4215.092413136155
  posture: 173.72353152082962
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.1689369398985034e-06
    stance_foot_height_m: 9.981509322201654e-07
    rod_closure_m: 1.3715872881903124e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.683302174310561e-06
    average_torso_yaw_rad: 4.932688380725279e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.178278776221858e-11
    touchdown_foot_height_m: 1.3022846689914047e-12
    impact_velocity_xy_mps: 2.1405099914773018e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.105427357601002e-15
  worst_violation: 9.683302174310561e-06
  forward_simulation:
    pelvis_deviation_m: 4.851393007126147e-06
    swing_foot_deviation_m: 2.8082569212270935e-05
    forward_sim_deviation_m: 2.8082569212270935e-05
    integrator_steps: 101
  forward_sim_deviation_m: 2.8082569212270935e-05
  periodicity_residual: 3.593766839671275e-08
  dynamics_residual_N: 0.5090800942475227
  pair:
    periodicity_a_to_b: 2.12121040732427e-08
    periodicity_b_to_a: 3.593766839671275e-08
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_m0_30_h_m0_05
step_cost:
  total: 4300.999982305785
  torque: 4134.9027101879465
  posture: 166.0972721178383
problem_key: 03c4d06d30c88664
