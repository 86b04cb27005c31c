problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.1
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
iterations: 13
solve_time_s: 8.2259181279951
dynamics_time_s: 2.2836677379746106
cost:
  total: 4376.696783922893
  torque: 4262.104717071996
  posture: 114.59206685089706
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.5007268023152784e-06
    stance_foot_height_m: 1.0088304113337054e-06
    rod_closure_m: 1.1256462428832492e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0052974118932781e-05
    average_torso_yaw_rad: 2.847445032332866e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.99754662756618e-11
    touchdown_foot_height_m: 6.7573446838054e-12
    impact_velocity_xy_mps: 1.317081999019365e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.2027713814386516e-12
  worst_violation: 1.0052974118932781e-05
  forward_simulation:
    pelvis_deviation_m: 7.0561092258962904e-06
    swing_foot_deviation_m: 2.9078001383302623e-05
    forward_sim_deviation_m: 2.9078001383302623e-05
    integrator_steps: 102
  forward_sim_deviation_m: 2.9078001383302623e-05
  periodicity_residual: 2.226363615687177e-08
  dynamics_residual_N: 0.3143419514254333
  pair:
    periodicity_a_to_b: 2.226363615687177e-08
    periodicity_b_to_a: 1.9238895032636094e-08
    average_sagittal_velocity_mps: 0.400000000000006
    average_lateral_velocity_mps: -0.0999999999999945
    average_sagittal_velocity_error_mps: 5.995204332975845e-15
    average_lateral_velocity_error_mps: 5.509481759702339e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_p0_10_h_m0_10
step_cost:
  total: 4416.00858454333
  torque: 4297.525218384637
  posture: 118.48336615869248
problem_key: 4ecff471691a9118
