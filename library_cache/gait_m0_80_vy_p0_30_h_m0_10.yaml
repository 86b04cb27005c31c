problem:
  speed_mps: -0.8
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
iterations: 39
solve_time_s: 22.91120667799987
dynamics_time_s: 7.316929900989635
cost:
  total: 4483.531795413984
  torque: 4300.029623673323
  posture: 183.50217174066114
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.952825078839094e-06
    stance_foot_height_m: 2.9528250743704465e-06
    rod_closure_m: 1.3596623826828136e-10
    friction_cone_N: 3.417042248890582e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3161918102888963e-05
    average_torso_yaw_rad: 4.1655432978069014e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.320349323841542e-11
    touchdown_foot_height_m: 5.892730747802943e-12
    impact_velocity_xy_mps: 1.3204836529778774e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.529709940470639e-14
  worst_violation: 1.3161918102888963e-05
  forward_simulation:
    pelvis_deviation_m: 1.2233184188642394e-05
    swing_foot_deviation_m: 0.00014266691052024054
    forward_sim_deviation_m: 0.00014266691052024054
    integrator_steps: 98
  forward_sim_deviation_m: 0.00014266691052024054
  periodicity_residual: 1.355981333328593e-06
  dynamics_residual_N: 0.3340098637256368
  pair:
    periodicity_a_to_b: 1.355981333328593e-06
    periodicity_b_to_a: 2.1980017472778002e-08
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_m0_30_h_m0_10
step_cost:
  total: 4440.051500633518
  torque: 4256.288495805616
  posture: 183.7630048279022
problem_key: 8e27e283544377a5
