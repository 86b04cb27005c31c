problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.3
  step_height_m: 0.05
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
iterations: 10
solve_time_s: 4.317765708998195
dynamics_time_s: 1.0027044989692513
cost:
  total: 4384.247888490483
  torque: 4275.713629637758
  posture: 108.53425885272598
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.085095248855367e-08
    stance_foot_height_m: 7.284856350792124e-08
    rod_closure_m: 6.221656523308638e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.234478575723845e-08
    average_torso_yaw_rad: 3.1046427072310527e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.910410826168278e-12
    touchdown_foot_height_m: 9.46465128492946e-13
    impact_velocity_xy_mps: 2.4550035181841734e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0880185641326534e-13
  worst_violation: 3.1046427072310527e-07
  forward_simulation:
    pelvis_deviation_m: 4.21876026074421e-08
    swing_foot_deviation_m: 2.438031471021509e-06
    forward_sim_deviation_m: 2.438031471021509e-06
    integrator_steps: 113
  forward_sim_deviation_m: 2.438031471021509e-06
  periodicity_residual: 3.997936204314101e-09
  dynamics_residual_N: 0.04614308030393044
  pair:
    periodicity_a_to_b: 3.904778278496224e-09
    periodicity_b_to_a: 3.997936204314101e-09
    average_sagittal_velocity_mps: -0.2000000000000001
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_30_h_p0_05
step_cost:
  total: 4549.061158804108
  torque: 4439.516908809733
  posture: 109.54424999437565
problem_key: 77a803530f2fb4ce
