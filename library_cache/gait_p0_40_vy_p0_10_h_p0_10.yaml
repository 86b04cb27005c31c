problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.1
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
solve_time_s: 12.066314460003923
dynamics_time_s: 3.5534602400221047
cost:
  total: 4638.973879726938
  torque: 4520.307064897148
  posture: 118.66681482979084
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0989515634173284e-06
    stance_foot_height_m: 1.382883843922822e-06
    rod_closure_m: 2.6976021416658114e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1125179743067489e-05
    average_torso_yaw_rad: 3.931324720504812e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.3825606388256297e-11
    touchdown_foot_height_m: 2.1395663019063704e-12
    impact_velocity_xy_mps: 8.544387419817667e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2707612739859542e-12
  worst_violation: 1.1125179743067489e-05
  forward_simulation:
    pelvis_deviation_m: 1.052380046295305e-05
    swing_foot_deviation_m: 5.0824312315788384e-05
    forward_sim_deviation_m: 5.0824312315788384e-05
    integrator_steps: 101
  forward_sim_deviation_m: 5.0824312315788384e-05
  periodicity_residual: 1.7577246769207022e-08
  dynamics_residual_N: 0.25084302875395004
  pair:
    periodicity_a_to_b: 1.6801357638485115e-08
    periodicity_b_to_a: 1.7577246769207022e-08
    average_sagittal_velocity_mps: 0.40000000000000185
    average_lateral_velocity_mps: 0.09999999999999953
    average_sagittal_velocity_error_mps: 1.8318679906315083e-15
    average_lateral_velocity_error_mps: 4.718447854656915e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_m0_10_h_p0_10
step_cost:
  total: 4653.95040791267
  torque: 4537.759249937132
  posture: 116.19115797553789
problem_key: 790f6f56f047813e
