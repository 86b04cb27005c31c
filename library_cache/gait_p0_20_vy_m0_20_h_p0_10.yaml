problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.2
  step_height_m: 0.1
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
iterations: 10
solve_time_s: 3.61155070199311
dynamics_time_s: 0.822982602956472
cost:
  total: 4704.260440653722
  torque: 4617.549073113641
  posture: 86.71136754008151
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.071674303944398e-08
    stance_foot_height_m: 7.423700918579579e-08
    rod_closure_m: 9.30032717505469e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 5.1006767293263e-08
    average_torso_yaw_rad: 3.7806605127782555e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.9934772139373733e-10
    touchdown_foot_height_m: 2.924704922691035e-11
    impact_velocity_xy_mps: 1.7541637088204498e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.310685059432217e-13
  worst_violation: 3.7806605127782555e-07
  forward_simulation:
    pelvis_deviation_m: 1.3736245084600076e-07
    swing_foot_deviation_m: 3.0095535215001207e-06
    forward_sim_deviation_m: 3.0095535215001207e-06
    integrator_steps: 113
  forward_sim_deviation_m: 3.0095535215001207e-06
  periodicity_residual: 4.042937318260442e-09
  dynamics_residual_N: 0.07804000941155209
  pair:
    periodicity_a_to_b: 3.80245879227914e-09
    periodicity_b_to_a: 4.042937318260442e-09
    average_sagittal_velocity_mps: 0.2000000000000002
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 1.942890293094024e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_20_h_p0_10
step_cost:
  total: 4615.565027721036
  torque: 4530.414644998434
  posture: 85.15038272260232
problem_key: 6cd0ede632b03bf7
