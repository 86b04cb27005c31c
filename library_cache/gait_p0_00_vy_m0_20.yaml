problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.2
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
iterations: 15
solve_time_s: 7.206997631001286
dynamics_time_s: 1.6937995260232128
cost:
  total: 3854.5387757126823
  torque: 3782.303468062646
  posture: 72.23530765003632
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 6.133177726797001e-08
    stance_foot_height_m: 3.6558211617687686e-08
    rod_closure_m: 2.2183366255035253e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 4.5509939972067907e-08
    average_torso_yaw_rad: 2.8738550502615493e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2950221309940267e-12
    touchdown_foot_height_m: 3.283207039572744e-13
    impact_velocity_xy_mps: 8.849684440120908e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.9968028886505635e-15
  worst_violation: 2.8738550502615493e-07
  forward_simulation:
    pelvis_deviation_m: 9.837819765897151e-08
    swing_foot_deviation_m: 1.0270918689788455e-06
    forward_sim_deviation_m: 1.0270918689788455e-06
    integrator_steps: 110
  forward_sim_deviation_m: 1.0270918689788455e-06
  periodicity_residual: 4.1708326792289085e-09
  dynamics_residual_N: 0.01787833476294054
  pair:
    periodicity_a_to_b: 4.1708326792289085e-09
    periodicity_b_to_a: 4.017877142103998e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_p0_20
step_cost:
  total: 3852.879984051698
  torque: 3780.385004428029
  posture: 72.49497962366942
problem_key: 78efb42d3b6cfb31
