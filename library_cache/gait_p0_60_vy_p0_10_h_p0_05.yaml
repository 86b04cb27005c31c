problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.1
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
solve_time_s: 3.975899994999054
dynamics_time_s: 1.079582035970816
cost:
  total: 4303.979185541269
  torque: 4168.361784705437
  posture: 135.61740083583206
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.305536657934426e-06
    stance_foot_height_m: 9.52444471589986e-07
    rod_closure_m: 1.965361207112437e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1141177976541406e-05
    average_torso_yaw_rad: 5.153832804830668e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.272378616209194e-11
    touchdown_foot_height_m: 9.39606725758324e-12
    impact_velocity_xy_mps: 3.04023028974143e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.8119286333303535e-12
  worst_violation: 1.1141177976541406e-05
  forward_simulation:
    pelvis_deviation_m: 9.51230296276243e-06
    swing_foot_deviation_m: 3.82445637402064e-05
    forward_sim_deviation_m: 3.82445637402064e-05
    integrator_steps: 101
  forward_sim_deviation_m: 3.82445637402064e-05
  periodicity_residual: 2.2366868801526607e-08
  dynamics_residual_N: 0.394277315065656
  pair:
    periodicity_a_to_b: 1.993545861722623e-08
    periodicity_b_to_a: 2.2366868801526607e-08
    average_sagittal_velocity_mps: 0.6000000000000018
    average_lateral_velocity_mps: 0.10000000000000633
    average_sagittal_velocity_error_mps: 1.7763568394002505e-15
    average_lateral_velocity_error_mps: 6.328271240363392e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_60_vy_m0_10_h_p0_05
step_cost:
  total: 4311.87983056402
  torque: 4178.398506849549
  posture: 133.48132371447062
problem_key: 787ee16c11ca4154
