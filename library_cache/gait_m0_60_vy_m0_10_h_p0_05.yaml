problem:
  speed_mps: -0.6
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
iterations: 12
solve_time_s: 7.073092364997137
dynamics_time_s: 1.7529777809904772
cost:
  total: 4219.37297317985
  torque: 4086.1809711444557
  posture: 133.19200203539378
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.9098166987724374e-06
    stance_foot_height_m: 1.127725241495403e-06
    rod_closure_m: 2.384866748528225e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0996482589333903e-05
    average_torso_yaw_rad: 5.000814352960729e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.2696781391395456e-11
    touchdown_foot_height_m: 4.966846378628986e-12
    impact_velocity_xy_mps: 1.5751743832892462e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.8169910021015312e-12
  worst_violation: 1.0996482589333903e-05
  forward_simulation:
    pelvis_deviation_m: 1.4940541638505846e-05
    swing_foot_deviation_m: 0.00016912483417249675
    forward_sim_deviation_m: 0.00016912483417249675
    integrator_steps: 101
  forward_sim_deviation_m: 0.00016912483417249675
  periodicity_residual: 3.421150052140831e-08
  dynamics_residual_N: 0.3696375657402111
  pair:
    periodicity_a_to_b: 2.440282009796846e-08
    periodicity_b_to_a: 3.421150052140831e-08
    average_sagittal_velocity_mps: -0.6000000000000032
    average_lateral_velocity_mps: -0.09999999999999791
    average_sagittal_velocity_error_mps: 3.219646771412954e-15
    average_lateral_velocity_error_mps: 2.095545958979983e-15
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_p0_10_h_p0_05
step_cost:
  total: 4192.286420089199
  torque: 4060.9155009750993
  posture: 131.37091911409945
problem_key: f86dd8aac3a21af4
