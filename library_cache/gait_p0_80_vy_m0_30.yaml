problem:
  speed_mps: 0.8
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
solve_time_s: 11.740514441000414
dynamics_time_s: 3.5100248260205262
cost:
  total: 4091.308010695515
  torque: 3923.0500196058224
  posture: 168.25799108969255
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.7765230330017987e-06
    stance_foot_height_m: 1.3656743020687423e-06
    rod_closure_m: 1.345556999154951e-10
    friction_cone_N: 1.270269486994767e-06
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.483703833516492e-06
    average_torso_yaw_rad: 5.517445419685532e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.3204487413635876e-10
    touchdown_foot_height_m: 1.309632263746252e-11
    impact_velocity_xy_mps: 8.54094572844133e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.549516567451064e-14
  worst_violation: 9.483703833516492e-06
  forward_simulation:
    pelvis_deviation_m: 9.814188166326387e-06
    swing_foot_deviation_m: 7.553551819365085e-05
    forward_sim_deviation_m: 7.553551819365085e-05
    integrator_steps: 101
  forward_sim_deviation_m: 7.553551819365085e-05
  periodicity_residual: 4.463246128239007e-08
  dynamics_residual_N: 0.653595673419229
  pair:
    periodicity_a_to_b: 4.463246128239007e-08
    periodicity_b_to_a: 2.1415477391428794e-08
    average_sagittal_velocity_mps: 0.8000000000000005
    average_lateral_velocity_mps: -0.2999999999999997
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-16
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_p0_30
step_cost:
  total: 4056.3058283078626
  torque: 3884.012452381645
  posture: 172.29337592621778
problem_key: ecf65939c97cd819
