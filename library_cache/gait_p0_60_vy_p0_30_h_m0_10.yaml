problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.3
  step_height_m: -0.1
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
iterations: 13
solve_time_s: 10.7987799659968
dynamics_time_s: 2.912003890982305
cost:
  total: 4562.426726806067
  torque: 4392.524251881893
  posture: 169.90247492417382
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.993477090512675e-06
    stance_foot_height_m: 1.3677422687763396e-06
    rod_closure_m: 1.363630319772824e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.650804147133887e-06
    average_torso_yaw_rad: 3.6167996541832705e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.089099824372898e-12
    touchdown_foot_height_m: 8.038847365554602e-13
    impact_velocity_xy_mps: 3.138840576344393e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.3720582709738665e-13
  worst_violation: 9.650804147133887e-06
  forward_simulation:
    pelvis_deviation_m: 4.011789194855094e-06
    swing_foot_deviation_m: 4.529283940765844e-05
    forward_sim_deviation_m: 4.529283940765844e-05
    integrator_steps: 101
  forward_sim_deviation_m: 4.529283940765844e-05
  periodicity_residual: 3.6477250109356874e-08
  dynamics_residual_N: 0.40533217520293974
  pair:
    periodicity_a_to_b: 2.0056968974557776e-08
    periodicity_b_to_a: 3.6477250109356874e-08
    average_sagittal_velocity_mps: 0.6000000000000009
    average_lateral_velocity_mps: 0.29999999999999766
    average_sagittal_velocity_error_mps: 8.881784197001252e-16
    average_lateral_velocity_error_mps: 2.3314683517128287e-15
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_m0_30_h_m0_10
step_cost:
  total: 4475.784615305772
  torque: 4314.689492846811
  posture: 161.09512245896065
problem_key: bd29a2e2a026880c
