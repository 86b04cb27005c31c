problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.3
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
iterations: 19
solve_time_s: 11.498971314998926
dynamics_time_s: 3.8546948669973062
cost:
  total: 4240.649513561736
  torque: 4132.4900816509935
  posture: 108.15943191074251
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.412091270971196e-06
    stance_foot_height_m: 7.595478695512914e-07
    rod_closure_m: 1.0623624202565907e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.576679494187888e-06
    average_torso_yaw_rad: 2.6656163893106887e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.7748459125388815e-11
    touchdown_foot_height_m: 1.62948821103015e-12
    impact_velocity_xy_mps: 3.097869183399382e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.950883898871325e-12
  worst_violation: 7.576679494187888e-06
  forward_simulation:
    pelvis_deviation_m: 4.6097734202146695e-06
    swing_foot_deviation_m: 3.578059142880176e-05
    forward_sim_deviation_m: 3.578059142880176e-05
    integrator_steps: 101
  forward_sim_deviation_m: 3.578059142880176e-05
  periodicity_residual: 3.560484351794457e-08
  dynamics_residual_N: 0.3004806372798754
  pair:
    periodicity_a_to_b: 1.7024965215384213e-08
    periodicity_b_to_a: 3.560484351794457e-08
    average_sagittal_velocity_mps: 0.400000000000002
    average_lateral_velocity_mps: 0.3000000000000004
    average_sagittal_velocity_error_mps: 1.9984014443252818e-15
    average_lateral_velocity_error_mps: 3.885780586188048e-16
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_30_h_m0_05
step_cost:
  total: 4113.249956345962
  torque: 4008.695299689677
  posture: 104.55465665628554
problem_key: 42cc51a9f2597b18
