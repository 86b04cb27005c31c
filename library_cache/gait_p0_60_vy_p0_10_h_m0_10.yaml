problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.1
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
iterations: 17
solve_time_s: 5.417887937001069
dynamics_time_s: 1.3771362339684856
cost:
  total: 4469.716959929965
  torque: 4329.174256482646
  posture: 140.54270344731907
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1768682355028925e-07
    stance_foot_height_m: 1.1568546065543472e-07
    rod_closure_m: 8.97876217820226e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.6829585046253362e-07
    average_torso_yaw_rad: 3.6658899652203605e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.2088301039227163e-12
    touchdown_foot_height_m: 3.2124303217528904e-13
    impact_velocity_xy_mps: 1.1872548083546874e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.7763568394002505e-15
  worst_violation: 3.6658899652203605e-07
  forward_simulation:
    pelvis_deviation_m: 3.222689627717829e-07
    swing_foot_deviation_m: 7.472891974228815e-06
    forward_sim_deviation_m: 7.472891974228815e-06
    integrator_steps: 105
  forward_sim_deviation_m: 7.472891974228815e-06
  periodicity_residual: 4.453566848638957e-09
  dynamics_residual_N: 0.10711882519585103
  pair:
    periodicity_a_to_b: 4.432193057013478e-09
    periodicity_b_to_a: 4.453566848638957e-09
    average_sagittal_velocity_mps: 0.6
    average_lateral_velocity_mps: 0.10000000000000005
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 4.163336342344337e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_60_vy_m0_10_h_m0_10
step_cost:
  total: 4440.129911117055
  torque: 4302.286324765766
  posture: 137.84358635128862
problem_key: c7ee127b19353929
