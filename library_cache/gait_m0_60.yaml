problem:
  speed_mps: -0.6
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
iterations: 11
solve_time_s: 1.4581113230015035
dynamics_time_s: 0.44003856203198666
cost:
  total: 3757.512968152024
  torque: 3628.220989790409
  posture: 129.2919783616146
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.4626668847494972e-06
    stance_foot_height_m: 5.836201084560844e-07
    rod_closure_m: 1.5429801880628702e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.90159979697708e-06
    average_torso_yaw_rad: 5.149331640198675e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.918960937186749e-12
    touchdown_foot_height_m: 3.858525304822891e-11
    impact_velocity_xy_mps: 1.0252668956878264e-09
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.3433698597964394e-14
    unit_quaternion: 1.1551004597265546e-10
  worst_violation: 9.90159979697708e-06
  forward_simulation:
    pelvis_deviation_m: 1.0041473336507313e-05
    swing_foot_deviation_m: 0.0001300478740394219
    forward_sim_deviation_m: 0.0001300478740394219
    integrator_steps: 101
  forward_sim_deviation_m: 0.0001300478740394219
  periodicity_residual: 2.6108013473358227e-08
  dynamics_residual_N: 0.33292538386669435
initial_guess: warm-primal-dual
problem_key: 79c481ae1a8dba5a
