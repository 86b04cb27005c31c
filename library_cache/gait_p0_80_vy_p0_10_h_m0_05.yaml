problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.1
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
iterations: 10
solve_time_s: 6.973330884000461
dynamics_time_s: 1.855052449987852
cost:
  total: 4310.905652606263
  torque: 4171.890254709231
  posture: 139.01539789703216
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.396095486967287e-06
    stance_foot_height_m: 8.430584979221556e-07
    rod_closure_m: 1.3645828911279523e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.892647359829548e-06
    average_torso_yaw_rad: 5.227470997032618e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.5347223687377635e-10
    touchdown_foot_height_m: 1.6064947983007727e-11
    impact_velocity_xy_mps: 1.1344944948754598e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.949196856316121e-14
  worst_violation: 9.892647359829548e-06
  forward_simulation:
    pelvis_deviation_m: 5.783962729923252e-06
    swing_foot_deviation_m: 2.517441704412665e-05
    forward_sim_deviation_m: 2.517441704412665e-05
    integrator_steps: 100
  forward_sim_deviation_m: 2.517441704412665e-05
  periodicity_residual: 2.8009719654775722e-08
  dynamics_residual_N: 0.47371088371312986
  pair:
    periodicity_a_to_b: 2.3843621299590723e-08
    periodicity_b_to_a: 2.8009719654775722e-08
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: 0.10000000000000012
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_80_vy_m0_10_h_m0_05
step_cost:
  total: 4280.41189210107
  torque: 4144.001242971999
  posture: 136.41064912907143
problem_key: 16b67251a438ecd7
