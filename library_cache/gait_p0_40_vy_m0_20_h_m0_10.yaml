problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.2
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
iterations: 11
solve_time_s: 5.212057626005844
dynamics_time_s: 1.5523302810179302
cost:
  total: 4437.67660447918
  torque: 4335.768405632136
  posture: 101.90819884704462
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.6467323065447754e-06
    stance_foot_height_m: 1.1180747148051284e-06
    rod_closure_m: 1.0880629730536384e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0173212915642383e-05
    average_torso_yaw_rad: 2.5826165173261197e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.1335628741593535e-11
    touchdown_foot_height_m: 3.819639049496004e-12
    impact_velocity_xy_mps: 4.572310759176634e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.4431125445498765e-13
  worst_violation: 1.0173212915642383e-05
  forward_simulation:
    pelvis_deviation_m: 8.321235833450615e-06
    swing_foot_deviation_m: 4.649806703522644e-05
    forward_sim_deviation_m: 4.649806703522644e-05
    integrator_steps: 101
  forward_sim_deviation_m: 4.649806703522644e-05
  periodicity_residual: 2.593693393393437e-08
  dynamics_residual_N: 0.30470041206952203
  pair:
    periodicity_a_to_b: 2.593693393393437e-08
    periodicity_b_to_a: 1.7711073940773758e-08
    average_sagittal_velocity_mps: 0.40000000000000213
    average_lateral_velocity_mps: -0.20000000000000032
    average_sagittal_velocity_error_mps: 2.1094237467877974e-15
    average_lateral_velocity_error_mps: 3.0531133177191805e-16
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_20_h_m0_10
step_cost:
  total: 4511.5198223209345
  torque: 4405.611601663685
  posture: 105.90822065724926
problem_key: ccb72bf5a2652e1b
