problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.2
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
iterations: 15
solve_time_s: 3.9452848640066804
dynamics_time_s: 0.9008265469892649
cost:
  total: 4429.669875482286
  torque: 4325.600454362054
  posture: 104.0694211202325
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0032525753211896e-07
    stance_foot_height_m: 8.748172027062129e-08
    rod_closure_m: 7.652500855215294e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.203304785218176e-08
    average_torso_yaw_rad: 2.1041793931778356e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.5917152069513955e-12
    touchdown_foot_height_m: 4.619915561221433e-13
    impact_velocity_xy_mps: 8.250574702606261e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.884981308350689e-15
  worst_violation: 2.1041793931778356e-07
  forward_simulation:
    pelvis_deviation_m: 1.6156323154093757e-07
    swing_foot_deviation_m: 1.1714947270860932e-06
    forward_sim_deviation_m: 1.1714947270860932e-06
    integrator_steps: 112
  forward_sim_deviation_m: 1.1714947270860932e-06
  periodicity_residual: 4.22410417755259e-09
  dynamics_residual_N: 0.07534526639560646
  pair:
    periodicity_a_to_b: 4.22410417755259e-09
    periodicity_b_to_a: 4.147533871901032e-09
    average_sagittal_velocity_mps: 0.4000000000000002
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 1.6653345369377348e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_20_h_m0_10
step_cost:
  total: 4502.6145149093
  torque: 4395.128925818497
  posture: 107.48558909080337
problem_key: 8cae5a488a39adc2
