problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.2
  step_height_m: -0.05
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
solve_time_s: 3.920659164999961
dynamics_time_s: 0.9955252399959136
cost:
  total: 4506.360487063052
  torque: 4351.745459373833
  posture: 154.6150276892186
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.013714363619968e-06
    stance_foot_height_m: 1.2272805534618847e-06
    rod_closure_m: 1.606665911424443e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0243867991568884e-05
    average_torso_yaw_rad: 5.595909926387442e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.0091093019134775e-11
    touchdown_foot_height_m: 3.240359369716117e-12
    impact_velocity_xy_mps: 2.5399242171292302e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.638334409421077e-14
  worst_violation: 1.0243867991568884e-05
  forward_simulation:
    pelvis_deviation_m: 5.795492338312707e-06
    swing_foot_deviation_m: 2.375228839366392e-05
    forward_sim_deviation_m: 2.375228839366392e-05
    integrator_steps: 102
  forward_sim_deviation_m: 2.375228839366392e-05
  periodicity_residual: 3.1707775960398976e-08
  dynamics_residual_N: 0.6174823674020615
  pair:
    periodicity_a_to_b: 2.3921624237033257e-08
    periodicity_b_to_a: 3.1707775960398976e-08
    average_sagittal_velocity_mps: 1.0
    average_lateral_velocity_mps: 0.2000000000000001
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_20_h_m0_05
step_cost:
  total: 4445.357066881191
  torque: 4296.123249391939
  posture: 149.2338174892519
problem_key: e0a7b6812561c0af
