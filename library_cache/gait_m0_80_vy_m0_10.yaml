problem:
  speed_mps: -0.8
  lateral_speed_mps: -0.1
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
iterations: 17
solve_time_s: 16.275932513999578
dynamics_time_s: 4.730671799996344
cost:
  total: 3884.6218963815627
  torque: 3749.372425489237
  posture: 135.24947089232603
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0494682076294124e-06
    stance_foot_height_m: 9.360658149576428e-07
    rod_closure_m: 1.5814571874273042e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.383593523897639e-06
    average_torso_yaw_rad: 4.918091297471776e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.520086039612337e-13
    touchdown_foot_height_m: 6.375386329970922e-13
    impact_velocity_xy_mps: 3.552713678800501e-15
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.440892098500626e-16
  worst_violation: 9.383593523897639e-06
  forward_simulation:
    pelvis_deviation_m: 9.745854975720647e-06
    swing_foot_deviation_m: 0.00014231351386533782
    forward_sim_deviation_m: 0.00014231351386533782
    integrator_steps: 103
  forward_sim_deviation_m: 0.00014231351386533782
  periodicity_residual: 9.441665779763575e-08
  dynamics_residual_N: 0.4446132229686164
  pair:
    periodicity_a_to_b: 2.630665318914538e-08
    periodicity_b_to_a: 9.441665779763575e-08
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: -0.10000000000000002
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_80_vy_p0_10
step_cost:
  total: 3859.305270420431
  torque: 3725.501269686377
  posture: 133.80400073405403
problem_key: c295b21718baa561
