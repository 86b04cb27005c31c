problem:
  speed_mps: -0.4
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
iterations: 22
solve_time_s: 7.424507880998135
dynamics_time_s: 2.63756166301755
cost:
  total: 3964.811422486692
  torque: 3836.7643122289533
  posture: 128.04711025773886
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3941272251488668e-06
    stance_foot_height_m: 9.80836902128579e-07
    rod_closure_m: 1.064938137673721e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.749036811175466e-06
    average_torso_yaw_rad: 3.679470992538729e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.142144370078231e-11
    touchdown_foot_height_m: 3.3161598467223996e-12
    impact_velocity_xy_mps: 2.639758550637694e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 4.440892098500626e-16
    unit_quaternion: 7.331912854624534e-13
  worst_violation: 8.749036811175466e-06
  forward_simulation:
    pelvis_deviation_m: 9.007934914277031e-06
    swing_foot_deviation_m: 8.495352431569294e-05
    forward_sim_deviation_m: 8.495352431569294e-05
    integrator_steps: 101
  forward_sim_deviation_m: 8.495352431569294e-05
  periodicity_residual: 2.514165436257043e-08
  dynamics_residual_N: 0.20138376649265766
initial_guess: warm-primal-dual
problem_key: 3476579f121d65aa
