problem:
  speed_mps: 0.6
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
iterations: 15
solve_time_s: 11.936495615998865
dynamics_time_s: 3.5205980809842004
cost:
  total: 3950.46306162321
  torque: 3790.4941495112794
  posture: 159.9689121119307
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.746115984234021e-06
    stance_foot_height_m: 1.0820095888083858e-06
    rod_closure_m: 1.5420087429163232e-10
    friction_cone_N: 1.4880514507778012e-06
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.779508437073772e-06
    average_torso_yaw_rad: 4.153406463452535e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.621149034234686e-11
    touchdown_foot_height_m: 8.060573042367736e-12
    impact_velocity_xy_mps: 3.676614568348668e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.39648317751562e-14
  worst_violation: 9.779508437073772e-06
  forward_simulation:
    pelvis_deviation_m: 9.902582876209827e-06
    swing_foot_deviation_m: 7.001810876630044e-05
    forward_sim_deviation_m: 7.001810876630044e-05
    integrator_steps: 101
  forward_sim_deviation_m: 7.001810876630044e-05
  periodicity_residual: 5.8732832375341104e-08
  dynamics_residual_N: 0.5745946394880868
  pair:
    periodicity_a_to_b: 5.8732832375341104e-08
    periodicity_b_to_a: 2.2533211296860145e-08
    average_sagittal_velocity_mps: 0.5999999999999996
    average_lateral_velocity_mps: -0.2999999999999999
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_30
step_cost:
  total: 3915.7581029285316
  torque: 3751.5878043472203
  posture: 164.17029858131133
problem_key: 432c5acfe62e73e8
