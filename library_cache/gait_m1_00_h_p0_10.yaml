problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.0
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
iterations: 12
solve_time_s: 1.78806307099876
dynamics_time_s: 0.6071708209710778
cost:
  total: 4902.792783704448
  torque: 4772.835767133019
  posture: 129.957016571429
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.647864748614448e-06
    stance_foot_height_m: 2.6478826600853655e-06
    rod_closure_m: 4.130883413111519e-10
    friction_cone_N: 1.223730744811768e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.656380240233194e-05
    average_torso_yaw_rad: 2.39115495991862e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.2939615670526867e-10
    touchdown_foot_height_m: 2.245223451602385e-11
    impact_velocity_xy_mps: 6.4291558188322995e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 6.661338147750939e-16
    unit_quaternion: 3.9479530755670567e-13
  worst_violation: 1.656380240233194e-05
  forward_simulation:
    pelvis_deviation_m: 2.887742830803348e-05
    swing_foot_deviation_m: 0.0003423760227095065
    forward_sim_deviation_m: 0.0003423760227095065
    integrator_steps: 105
  forward_sim_deviation_m: 0.0003423760227095065
  periodicity_residual: 1.2906039137394743e-07
  dynamics_residual_N: 0.36726961378778
initial_guess: warm-primal-dual
problem_key: dbded1b8ce76b636
