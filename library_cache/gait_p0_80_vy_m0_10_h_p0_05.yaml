problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.1
  step_height_m: 0.05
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
iterations: 14
solve_time_s: 3.463840929995058
dynamics_time_s: 1.1915592408768134
cost:
  total: 4448.01060897987
  torque: 4307.312162269367
  posture: 140.69844671050328
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.227337995402978e-06
    stance_foot_height_m: 1.3611370977134607e-06
    rod_closure_m: 2.0365364949981313e-10
    friction_cone_N: 2.0499309754184517e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1307199176956126e-05
    average_torso_yaw_rad: 6.00577047591257e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.3167563508386404e-10
    touchdown_foot_height_m: 1.3285275657359819e-11
    impact_velocity_xy_mps: 1.2216079710303251e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.6407322429331543e-14
  worst_violation: 1.1307199176956126e-05
  forward_simulation:
    pelvis_deviation_m: 1.085025962374411e-05
    swing_foot_deviation_m: 6.187165918412726e-05
    forward_sim_deviation_m: 6.187165918412726e-05
    integrator_steps: 101
  forward_sim_deviation_m: 6.187165918412726e-05
  periodicity_residual: 2.541479604545316e-08
  dynamics_residual_N: 0.5891563990424711
  pair:
    periodicity_a_to_b: 2.541479604545316e-08
    periodicity_b_to_a: 2.1605884192865688e-08
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: -0.09999999999999998
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_80_vy_p0_10_h_p0_05
step_cost:
  total: 4439.52667611043
  torque: 4296.885171489918
  posture: 142.6415046205117
problem_key: c87efcce1dae78e1
