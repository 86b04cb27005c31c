problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.3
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
iterations: 12
solve_time_s: 11.345765957004915
dynamics_time_s: 3.4375088759843493
cost:
  total: 4799.735631272417
  torque: 4683.978243347531
  posture: 115.75738792488517
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 5.713305854013195e-06
    stance_foot_height_m: 1.5575881882542997e-06
    rod_closure_m: 2.5609392384495777e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1535316181862265e-05
    average_torso_yaw_rad: 4.386373320255455e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.857177525855821e-12
    touchdown_foot_height_m: 1.0827727603412995e-12
    impact_velocity_xy_mps: 1.5146994769565936e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.575717417130363e-13
  worst_violation: 1.1535316181862265e-05
  forward_simulation:
    pelvis_deviation_m: 1.9415939116528472e-05
    swing_foot_deviation_m: 0.0001240081573866638
    forward_sim_deviation_m: 0.0001240081573866638
    integrator_steps: 100
  forward_sim_deviation_m: 0.0001240081573866638
  periodicity_residual: 1.839756302857154e-08
  dynamics_residual_N: 0.5863144267655258
  pair:
    periodicity_a_to_b: 1.839756302857154e-08
    periodicity_b_to_a: 1.490219148081451e-08
    average_sagittal_velocity_mps: 0.3999999999999972
    average_lateral_velocity_mps: -0.3000000000000004
    average_sagittal_velocity_error_mps: 2.831068712794149e-15
    average_lateral_velocity_error_mps: 3.885780586188048e-16
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_30_h_p0_10
step_cost:
  total: 4684.291922657916
  torque: 4569.061293275937
  posture: 115.23062938197883
problem_key: 7375728a8cf8d821
