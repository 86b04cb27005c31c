problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.3
  step_height_m: 0.0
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
solve_time_s: 5.745398075996491
dynamics_time_s: 1.600834174976626
cost:
  total: 4003.4905140641868
  torque: 3898.346258655738
  posture: 105.14425540844849
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.048815422790341e-06
    stance_foot_height_m: 4.897333307427032e-07
    rod_closure_m: 1.4616863275307423e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.300357377153658e-06
    average_torso_yaw_rad: 2.7964772468313604e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.321198544331887e-10
    touchdown_foot_height_m: 4.397734953975885e-11
    impact_velocity_xy_mps: 6.399576736593193e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.946998201025508e-11
  worst_violation: 9.300357377153658e-06
  forward_simulation:
    pelvis_deviation_m: 1.0797821652265112e-05
    swing_foot_deviation_m: 0.00010545882995835808
    forward_sim_deviation_m: 0.00010545882995835808
    integrator_steps: 100
  forward_sim_deviation_m: 0.00010545882995835808
  periodicity_residual: 2.4293389300211743e-08
  dynamics_residual_N: 0.10322551418358827
  pair:
    periodicity_a_to_b: 2.4293389300211743e-08
    periodicity_b_to_a: 1.4475778575828713e-08
    average_sagittal_velocity_mps: 1.4918621893400541e-15
    average_lateral_velocity_mps: -0.2999999999999936
    average_sagittal_velocity_error_mps: 1.4918621893400541e-15
    average_lateral_velocity_error_mps: 6.38378239159465e-15
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_p0_30
step_cost:
  total: 4001.5565316150305
  torque: 3895.7691918756923
  posture: 105.78733973933824
problem_key: cf00387a68eba7ff
