problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.1
  step_height_m: 0.05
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
solve_time_s: 8.806805315005477
dynamics_time_s: 2.3772408349832403
cost:
  total: 4303.979185541309
  torque: 4168.361784563059
  posture: 135.61740097825003
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0327766447336693e-06
    stance_foot_height_m: 1.098075793855291e-06
    rod_closure_m: 1.8669232826340476e-10
    friction_cone_N: 8.868190664053749e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1462783287998963e-05
    average_torso_yaw_rad: 5.154234624304629e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.15051204721554e-10
    touchdown_foot_height_m: 1.3550015276475591e-11
    impact_velocity_xy_mps: 3.8863839230129926e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1819878409369267e-11
  worst_violation: 1.1462783287998963e-05
  forward_simulation:
    pelvis_deviation_m: 1.0773248074976309e-05
    swing_foot_deviation_m: 5.95445094322517e-05
    forward_sim_deviation_m: 5.95445094322517e-05
    integrator_steps: 101
  forward_sim_deviation_m: 5.95445094322517e-05
  periodicity_residual: 2.2366868801526607e-08
  dynamics_residual_N: 0.518062940659096
  pair:
    periodicity_a_to_b: 2.2366868801526607e-08
    periodicity_b_to_a: 1.9935455064512553e-08
    average_sagittal_velocity_mps: 0.6000000000000018
    average_lateral_velocity_mps: -0.10000000000000633
    average_sagittal_velocity_error_mps: 1.7763568394002505e-15
    average_lateral_velocity_error_mps: 6.328271240363392e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_60_vy_p0_10_h_p0_05
step_cost:
  total: 4296.078540241712
  torque: 4158.325062135793
  posture: 137.75347810591967
problem_key: 686e9555c48708bc
