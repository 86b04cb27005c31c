problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.3
  step_height_m: 0.05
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
iterations: 10
solve_time_s: 5.621319737998419
dynamics_time_s: 1.8013403459844994
cost:
  total: 4393.35083130304
  torque: 4284.62118724084
  posture: 108.72964406219957
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.3055345173154125e-06
    stance_foot_height_m: 1.0856511292595128e-06
    rod_closure_m: 1.5948531384424314e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.548866027500613e-06
    average_torso_yaw_rad: 3.3642202929497927e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.3006754947866675e-11
    touchdown_foot_height_m: 1.4283504934375912e-12
    impact_velocity_xy_mps: 3.3059032941706867e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.9984014443252818e-15
  worst_violation: 9.548866027500613e-06
  forward_simulation:
    pelvis_deviation_m: 1.6220699867421897e-05
    swing_foot_deviation_m: 0.0001406718590346174
    forward_sim_deviation_m: 0.0001406718590346174
    integrator_steps: 99
  forward_sim_deviation_m: 0.0001406718590346174
  periodicity_residual: 1.7474872660017127e-08
  dynamics_residual_N: 0.1560285958438108
  pair:
    periodicity_a_to_b: 1.7474872660017127e-08
    periodicity_b_to_a: 1.5485052684560685e-08
    average_sagittal_velocity_mps: -0.2000000000000001
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_p0_30_h_p0_05
step_cost:
  total: 4228.090117152155
  torque: 4119.978583788173
  posture: 108.11153336398152
problem_key: 6f8191152719af00
