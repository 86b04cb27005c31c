problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.3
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
iterations: 16
solve_time_s: 9.547734637002577
dynamics_time_s: 2.975318264005182
cost:
  total: 4429.507863478371
  torque: 4316.916264233196
  posture: 112.59159924517664
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.302563335998542e-06
    stance_foot_height_m: 1.749072284590314e-06
    rod_closure_m: 1.178491748632382e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.06097706190419e-06
    average_torso_yaw_rad: 2.7665211246212865e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.9849187047064068e-10
    touchdown_foot_height_m: 1.7706114352478153e-11
    impact_velocity_xy_mps: 7.591122869188283e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.1596058275008545e-12
  worst_violation: 9.06097706190419e-06
  forward_simulation:
    pelvis_deviation_m: 1.1255337468043705e-05
    swing_foot_deviation_m: 0.00010658780026685134
    forward_sim_deviation_m: 0.00010658780026685134
    integrator_steps: 100
  forward_sim_deviation_m: 0.00010658780026685134
  periodicity_residual: 4.040253165360497e-08
  dynamics_residual_N: 0.1787549510271944
  pair:
    periodicity_a_to_b: 4.040253165360497e-08
    periodicity_b_to_a: 2.2943794253382777e-08
    average_sagittal_velocity_mps: -0.40000000000000024
    average_lateral_velocity_mps: -0.29999999999999954
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 4.440892098500626e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_30_h_m0_10
step_cost:
  total: 4538.899395590738
  torque: 4423.036115630325
  posture: 115.86327996041335
problem_key: cf79c9c43f3ec6a9
