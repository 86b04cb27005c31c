problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.0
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
iterations: 9
solve_time_s: 3.1325636689944076
dynamics_time_s: 0.8681655880209291
cost:
  total: 4189.919980661842
  torque: 4056.047468126383
  posture: 133.87251253545833
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.3985456833741647e-06
    stance_foot_height_m: 1.1701819780177147e-06
    rod_closure_m: 1.4496748246273228e-10
    friction_cone_N: 3.6131200899151446e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.677397392619214e-06
    average_torso_yaw_rad: 6.47921400837026e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.458673949814705e-11
    touchdown_foot_height_m: 5.208056208516609e-12
    impact_velocity_xy_mps: 8.920968076666508e-13
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 0.0
    unit_quaternion: 5.995204332975845e-15
  worst_violation: 9.677397392619214e-06
  forward_simulation:
    pelvis_deviation_m: 8.571471746136405e-06
    swing_foot_deviation_m: 5.093174818735485e-05
    forward_sim_deviation_m: 5.093174818735485e-05
    integrator_steps: 102
  forward_sim_deviation_m: 5.093174818735485e-05
  periodicity_residual: 2.410765143068261e-08
  dynamics_residual_N: 0.6148476967092087
initial_guess: warm-primal-dual
problem_key: 8deea372331d3952
