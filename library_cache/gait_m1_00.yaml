problem:
  speed_mps: -1.0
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
iterations: 19
solve_time_s: 2.1977724699972896
dynamics_time_s: 0.7731117520670523
cost:
  total: 4036.972777734119
  torque: 3905.7538415858717
  posture: 131.21893614824754
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.6133558414381808e-06
    stance_foot_height_m: 1.2827651191607559e-06
    rod_closure_m: 1.8783774535791053e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.916911763527562e-06
    average_torso_yaw_rad: 2.650565178951257e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.1442520595299343e-11
    touchdown_foot_height_m: 2.507064000845105e-12
    impact_velocity_xy_mps: 4.45693482120646e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 8.881784197001252e-16
    unit_quaternion: 5.591083152012288e-13
  worst_violation: 9.916911763527562e-06
  forward_simulation:
    pelvis_deviation_m: 1.5105677902457932e-05
    swing_foot_deviation_m: 0.00020387536697882445
    forward_sim_deviation_m: 0.00020387536697882445
    integrator_steps: 104
  forward_sim_deviation_m: 0.00020387536697882445
  periodicity_residual: 5.76901906523819e-08
  dynamics_residual_N: 0.42090267819890226
initial_guess: warm-primal-dual
problem_key: 8e38ea7d36d3f20d
