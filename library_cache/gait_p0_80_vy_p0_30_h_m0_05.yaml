problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.3
  step_height_m: -0.05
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
solve_time_s: 4.63148109499889
dynamics_time_s: 1.1619060459779575
cost:
  total: 4379.660860500155
  torque: 4203.216185106203
  posture: 176.444675393951
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.432499212999927e-07
    stance_foot_height_m: 1.2809139764147215e-07
    rod_closure_m: 7.993372630465956e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.159623869978931e-07
    average_torso_yaw_rad: 4.1576491319954105e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.2736406657669e-13
    touchdown_foot_height_m: 6.290801213282293e-14
    impact_velocity_xy_mps: 1.030815905724014e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.172040739078511e-14
  worst_violation: 4.1576491319954105e-07
  forward_simulation:
    pelvis_deviation_m: 6.088439876403188e-07
    swing_foot_deviation_m: 6.223542885462789e-06
    forward_sim_deviation_m: 6.223542885462789e-06
    integrator_steps: 100
  forward_sim_deviation_m: 6.223542885462789e-06
  periodicity_residual: 4.360082739296445e-09
  dynamics_residual_N: 0.1475009679302719
  pair:
    periodicity_a_to_b: 4.3527055293424155e-09
    periodicity_b_to_a: 4.360082739296445e-09
    average_sagittal_velocity_mps: 0.8000000000000004
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_m0_30_h_m0_05
step_cost:
  total: 4294.525742547968
  torque: 4124.908045303225
  posture: 169.61769724474283
problem_key: 6e35b3700af451b7
