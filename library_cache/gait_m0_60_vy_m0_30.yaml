problem:
  speed_mps: -0.6
  lateral_speed_mps: -0.3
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
iterations: 14
solve_time_s: 9.393356543005211
dynamics_time_s: 2.736204538952734
cost:
  total: 3854.44940039642
  torque: 3693.9148230025776
  posture: 160.53457739384248
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.361497110331401e-06
    stance_foot_height_m: 7.936625193508129e-07
    rod_closure_m: 1.3687129207795579e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0031137642307927e-05
    average_torso_yaw_rad: 3.6676491277083494e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.2361540325137494e-11
    touchdown_foot_height_m: 2.885219840820241e-12
    impact_velocity_xy_mps: 7.857561823421122e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.3107293028724598e-12
  worst_violation: 1.0031137642307927e-05
  forward_simulation:
    pelvis_deviation_m: 1.0085379345925673e-05
    swing_foot_deviation_m: 9.980518448505042e-05
    forward_sim_deviation_m: 9.980518448505042e-05
    integrator_steps: 102
  forward_sim_deviation_m: 9.980518448505042e-05
  periodicity_residual: 2.6032269861975266e-07
  dynamics_residual_N: 0.3821552834617563
  pair:
    periodicity_a_to_b: 2.6356604732047373e-08
    periodicity_b_to_a: 2.6032269861975266e-07
    average_sagittal_velocity_mps: -0.599999999999999
    average_lateral_velocity_mps: -0.29999999999999916
    average_sagittal_velocity_error_mps: 9.992007221626409e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-16
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_p0_30
step_cost:
  total: 3787.686318460491
  torque: 3631.1886884979153
  posture: 156.49762996257545
problem_key: e7a4ec8ff385c016
