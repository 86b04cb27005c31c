problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.2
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
iterations: 16
solve_time_s: 8.34117129399965
dynamics_time_s: 2.0340509320085403
cost:
  total: 4199.44484068396
  torque: 4099.882183564378
  posture: 99.56265711958241
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1689280694782145e-07
    stance_foot_height_m: 9.039065707733274e-08
    rod_closure_m: 6.677369768226527e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.9259699943263265e-07
    average_torso_yaw_rad: 2.9179409958104193e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.736746156843135e-11
    touchdown_foot_height_m: 3.651308422281119e-12
    impact_velocity_xy_mps: 1.0563100741323161e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.728750807065808e-14
  worst_violation: 2.9179409958104193e-07
  forward_simulation:
    pelvis_deviation_m: 1.2522081656685637e-07
    swing_foot_deviation_m: 1.2678833201073763e-06
    forward_sim_deviation_m: 1.2678833201073763e-06
    integrator_steps: 108
  forward_sim_deviation_m: 1.2678833201073763e-06
  periodicity_residual: 3.923000813088606e-09
  dynamics_residual_N: 0.05445936176282906
  pair:
    periodicity_a_to_b: 3.923000813088606e-09
    periodicity_b_to_a: 3.786745250700108e-09
    average_sagittal_velocity_mps: -0.40000000000000047
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_20_h_p0_05
step_cost:
  total: 4127.820302942548
  torque: 4031.2597596637484
  posture: 96.56054327879886
problem_key: 86358c4560fe01ea
