problem:
  speed_mps: -0.6
  lateral_speed_mps: -0.2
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
iterations: 14
solve_time_s: 14.709507120001945
dynamics_time_s: 4.30783281303593
cost:
  total: 4070.783673243486
  torque: 3923.2983229317088
  posture: 147.48535031177718
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.70405178541544e-06
    stance_foot_height_m: 1.3179393355614022e-06
    rod_closure_m: 1.291379225776268e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.619366541494977e-06
    average_torso_yaw_rad: 4.0653652802328556e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.43244453366234e-12
    touchdown_foot_height_m: 1.5868209524150245e-12
    impact_velocity_xy_mps: 2.115970593186134e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.375077994860476e-14
  worst_violation: 9.619366541494977e-06
  forward_simulation:
    pelvis_deviation_m: 9.831046864377704e-06
    swing_foot_deviation_m: 0.00010528160316922444
    forward_sim_deviation_m: 0.00010528160316922444
    integrator_steps: 100
  forward_sim_deviation_m: 0.00010528160316922444
  periodicity_residual: 1.7183267803089208e-07
  dynamics_residual_N: 0.3344073406749999
  pair:
    periodicity_a_to_b: 2.4195383044323115e-08
    periodicity_b_to_a: 1.7183267803089208e-07
    average_sagittal_velocity_mps: -0.6
    average_lateral_velocity_mps: -0.20000000000000018
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_p0_20_h_m0_05
step_cost:
  total: 4099.5642082529
  torque: 3952.80850770914
  posture: 146.75570054376047
problem_key: 5bbe3f6615c2578f
