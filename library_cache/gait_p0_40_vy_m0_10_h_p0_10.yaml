problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.1
  step_height_m: 0.1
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
solve_time_s: 7.200931332998152
dynamics_time_s: 2.240248154012079
cost:
  total: 4638.973879710911
  torque: 4520.307064886014
  posture: 118.66681482489706
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.8960535593397507e-06
    stance_foot_height_m: 1.4752663803144217e-06
    rod_closure_m: 2.6871793679106304e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0950764841771516e-05
    average_torso_yaw_rad: 3.955363139188789e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.1390990952718743e-11
    touchdown_foot_height_m: 1.1050049764094183e-12
    impact_velocity_xy_mps: 1.0438094832920797e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.684341886080802e-14
  worst_violation: 1.0950764841771516e-05
  forward_simulation:
    pelvis_deviation_m: 1.573952045697468e-05
    swing_foot_deviation_m: 9.237116762444047e-05
    forward_sim_deviation_m: 9.237116762444047e-05
    integrator_steps: 100
  forward_sim_deviation_m: 9.237116762444047e-05
  periodicity_residual: 1.75772503219207e-08
  dynamics_residual_N: 0.4996893815300716
  pair:
    periodicity_a_to_b: 1.75772503219207e-08
    periodicity_b_to_a: 1.68013569723513e-08
    average_sagittal_velocity_mps: 0.40000000000000185
    average_lateral_velocity_mps: -0.09999999999999953
    average_sagittal_velocity_error_mps: 1.8318679906315083e-15
    average_lateral_velocity_error_mps: 4.718447854656915e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_p0_10_h_p0_10
step_cost:
  total: 4623.997351273519
  torque: 4502.854879628605
  posture: 121.14247164491334
problem_key: a249999356869a53
