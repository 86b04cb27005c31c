problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.3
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
iterations: 16
solve_time_s: 4.214849051000783
dynamics_time_s: 1.082263245996728
cost:
  total: 4551.575615038519
  torque: 4376.490023913553
  posture: 175.08559112496647
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.929287111596123e-07
    stance_foot_height_m: 1.2971002103651097e-07
    rod_closure_m: 1.0042744413851779e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1806738856023418e-07
    average_torso_yaw_rad: 2.97089067082066e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.3228522054688707e-12
    touchdown_foot_height_m: 3.366334988541553e-13
    impact_velocity_xy_mps: 1.2943125737852057e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.084022174945858e-14
  worst_violation: 2.97089067082066e-07
  forward_simulation:
    pelvis_deviation_m: 7.658972705077134e-07
    swing_foot_deviation_m: 1.6643805299898654e-05
    forward_sim_deviation_m: 1.6643805299898654e-05
    integrator_steps: 103
  forward_sim_deviation_m: 1.6643805299898654e-05
  periodicity_residual: 4.442913370539259e-09
  dynamics_residual_N: 0.2148816264216986
  pair:
    periodicity_a_to_b: 4.372747053338344e-09
    periodicity_b_to_a: 4.442913370539259e-09
    average_sagittal_velocity_mps: 0.5999999999999996
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_m0_30_h_m0_10
step_cost:
  total: 4470.209570439969
  torque: 4303.276908419696
  posture: 166.93266202027255
problem_key: a8acc63b1c7d9483
