problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.3
  step_height_m: -0.1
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
solve_time_s: 3.7625671650021104
dynamics_time_s: 0.9744162839488126
cost:
  total: 4683.42449954012
  torque: 4503.800859182171
  posture: 179.62364035794866
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.637768573675702e-07
    stance_foot_height_m: 1.0630226744690052e-07
    rod_closure_m: 9.709455461859307e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0742908455871808e-07
    average_torso_yaw_rad: 3.8463713282780795e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.730185708641821e-13
    touchdown_foot_height_m: 2.1341262090857072e-13
    impact_velocity_xy_mps: 1.0046255494167156e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.199040866595169e-14
  worst_violation: 3.8463713282780795e-07
  forward_simulation:
    pelvis_deviation_m: 3.396426550719974e-07
    swing_foot_deviation_m: 2.7740907081085985e-06
    forward_sim_deviation_m: 2.7740907081085985e-06
    integrator_steps: 109
  forward_sim_deviation_m: 2.7740907081085985e-06
  periodicity_residual: 4.533602604439579e-09
  dynamics_residual_N: 0.13279132691989304
  pair:
    periodicity_a_to_b: 4.533602604439579e-09
    periodicity_b_to_a: 4.513901030733791e-09
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: -0.30000000000000066
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 6.661338147750939e-16
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_p0_30_h_m0_10
step_cost:
  total: 4768.525777808476
  torque: 4581.131912608279
  posture: 187.39386520019673
problem_key: 731e68bbdc9baf88
