problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.0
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
iterations: 28
solve_time_s: 5.9576168449930265
dynamics_time_s: 2.1720917799539166
cost:
  total: 3962.4148674248218
  torque: 3872.5924533031734
  posture: 89.82241412164815
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5814442300143838e-06
    stance_foot_height_m: 7.049624024327295e-07
    rod_closure_m: 1.1060596882828122e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.255839976856739e-06
    average_torso_yaw_rad: 2.5492208839781195e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.7169525319538858e-11
    touchdown_foot_height_m: 2.4025434419705505e-12
    impact_velocity_xy_mps: 1.5868452385436882e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.498001805406602e-16
    unit_quaternion: 5.551115123125783e-15
  worst_violation: 9.255839976856739e-06
  forward_simulation:
    pelvis_deviation_m: 8.824089265557916e-06
    swing_foot_deviation_m: 7.502717906128614e-05
    forward_sim_deviation_m: 7.502717906128614e-05
    integrator_steps: 100
  forward_sim_deviation_m: 7.502717906128614e-05
  periodicity_residual: 1.8093446241262967e-08
  dynamics_residual_N: 0.17825873572671114
initial_guess: warm-primal-dual
problem_key: 7c2e36081136a1f4
