problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.3
  step_height_m: 0.0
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
iterations: 14
solve_time_s: 3.2897087349992944
dynamics_time_s: 0.7937462840345688
cost:
  total: 3986.3771917893073
  torque: 3886.1910358949654
  posture: 100.18615589434205
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 6.135975358367851e-08
    stance_foot_height_m: 4.494589696951712e-08
    rod_closure_m: 2.5144331061710545e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 3.130048948513372e-08
    average_torso_yaw_rad: 3.0472026700751123e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.904958594926628e-12
    touchdown_foot_height_m: 5.66796609646758e-13
    impact_velocity_xy_mps: 7.758153711470706e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.440892098500626e-15
  worst_violation: 3.0472026700751123e-07
  forward_simulation:
    pelvis_deviation_m: 1.0966178344611101e-07
    swing_foot_deviation_m: 1.1267512324553455e-06
    forward_sim_deviation_m: 1.1267512324553455e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.1267512324553455e-06
  periodicity_residual: 4.1808528861153604e-09
  dynamics_residual_N: 0.023921127885589755
  pair:
    periodicity_a_to_b: 4.1808528861153604e-09
    periodicity_b_to_a: 4.001078801607605e-09
    average_sagittal_velocity_mps: 0.20000000000000004
    average_lateral_velocity_mps: -0.2999999999999999
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_30
step_cost:
  total: 3979.68517425871
  torque: 3880.061157933253
  posture: 99.62401632545682
problem_key: 38dd792717ed439d
