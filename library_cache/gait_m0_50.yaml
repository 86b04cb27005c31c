problem:
  speed_mps: -0.5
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
iterations: 12
solve_time_s: 1.3562869189991034
dynamics_time_s: 0.3873655769857578
cost:
  total: 3715.027077792505
  torque: 3588.7533041365155
  posture: 126.27377365598983
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3020306615374455e-06
    stance_foot_height_m: 4.918468595252468e-07
    rod_closure_m: 1.4691636796015928e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0002766071763764e-05
    average_torso_yaw_rad: 4.701600605247578e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.334650049130831e-11
    touchdown_foot_height_m: 4.402180009410728e-12
    impact_velocity_xy_mps: 5.971225250367418e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.609823385706477e-15
    unit_quaternion: 1.3909762230923661e-11
  worst_violation: 1.0002766071763764e-05
  forward_simulation:
    pelvis_deviation_m: 9.992875855539378e-06
    swing_foot_deviation_m: 0.000111264143215904
    forward_sim_deviation_m: 0.000111264143215904
    integrator_steps: 101
  forward_sim_deviation_m: 0.000111264143215904
  periodicity_residual: 2.520053010712786e-08
  dynamics_residual_N: 0.2636235587079625
initial_guess: warm-primal-dual
problem_key: 02069e735c5bfea4
