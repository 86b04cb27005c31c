problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.2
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
solve_time_s: 6.573654991007061
dynamics_time_s: 1.6081898270349484
cost:
  total: 4199.444840691857
  torque: 4099.882183571408
  posture: 99.56265712044956
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.260758538325419e-08
    stance_foot_height_m: 8.175895908207886e-08
    rod_closure_m: 6.849454337043426e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.211958927458556e-08
    average_torso_yaw_rad: 2.928518525708532e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.105432206123792e-12
    touchdown_foot_height_m: 4.1251724258728473e-13
    impact_velocity_xy_mps: 1.3617198189354307e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.484501741648273e-14
  worst_violation: 2.928518525708532e-07
  forward_simulation:
    pelvis_deviation_m: 5.635100276603594e-08
    swing_foot_deviation_m: 2.523491919732966e-06
    forward_sim_deviation_m: 2.523491919732966e-06
    integrator_steps: 114
  forward_sim_deviation_m: 2.523491919732966e-06
  periodicity_residual: 3.923146030260227e-09
  dynamics_residual_N: 0.06771528647744773
  pair:
    periodicity_a_to_b: 3.786896241031457e-09
    periodicity_b_to_a: 3.923146030260227e-09
    average_sagittal_velocity_mps: -0.4000000000000004
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 3.885780586188048e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_m0_20_h_p0_05
step_cost:
  total: 4271.069378414284
  torque: 4168.504607458859
  posture: 102.56477095542519
problem_key: 83fd5f21724f27cd
