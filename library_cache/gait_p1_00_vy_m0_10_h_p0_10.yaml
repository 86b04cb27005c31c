problem:
  speed_mps: 1.0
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
iterations: 11
solve_time_s: 7.546818438997434
dynamics_time_s: 2.2124761010272778
cost:
  total: 5060.021141074381
  torque: 4907.410669108405
  posture: 152.6104719659761
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.276728021680108e-06
    stance_foot_height_m: 2.276730473198263e-06
    rod_closure_m: 3.2723335152695654e-10
    friction_cone_N: 2.0044893003371383e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2652947261660662e-05
    average_torso_yaw_rad: 6.63308503338466e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.9179504133279657e-11
    touchdown_foot_height_m: 1.7458534617986743e-12
    impact_velocity_xy_mps: 1.9999071843024296e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-15
  worst_violation: 1.2652947261660662e-05
  forward_simulation:
    pelvis_deviation_m: 1.35941478987099e-05
    swing_foot_deviation_m: 7.777897205522277e-05
    forward_sim_deviation_m: 7.777897205522277e-05
    integrator_steps: 103
  forward_sim_deviation_m: 7.777897205522277e-05
  periodicity_residual: 2.1735614197382347e-08
  dynamics_residual_N: 0.6509822566058414
  pair:
    periodicity_a_to_b: 2.1735614197382347e-08
    periodicity_b_to_a: 1.9865691758269577e-08
    average_sagittal_velocity_mps: 1.0
    average_lateral_velocity_mps: -0.10000000000000002
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_p0_10_h_p0_10
step_cost:
  total: 5050.233638547488
  torque: 4895.451550734901
  posture: 154.78208781258766
problem_key: d9ed26f4cc6bf57a
