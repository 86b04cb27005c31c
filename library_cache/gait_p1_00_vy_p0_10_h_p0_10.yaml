problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.1
  step_height_m: 0.1
  step_time_s: 0.4
  num_knots: 11
  refined_end_intervals: 2
  collocation: lobatto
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
    cold_start: auto
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    banded_stage_mu_init: 1.0e-07
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 12
solve_time_s: 3.448573456000304
dynamics_time_s: 0.8509676940011559
cost:
  total: 5042.811628671945
  torque: 4887.615185400817
  posture: 155.1964432711286
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.4895768245953844e-07
    stance_foot_height_m: 1.4895695714389756e-07
    rod_closure_m: 1.484108391736072e-10
    friction_cone_N: 1.0159963526026893e-10
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 2.9404836285329417e-06
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.7799988569597805e-07
    average_torso_yaw_rad: 5.720315821673358e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.3954587425664743e-11
    touchdown_foot_height_m: 2.5515978219203816e-12
    impact_velocity_xy_mps: 2.622878737118528e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.348077867343818e-14
  worst_violation: 2.9404836285329417e-06
  forward_simulation:
    pelvis_deviation_m: 5.176485252898747e-07
    swing_foot_deviation_m: 1.0601025706866348e-05
    forward_sim_deviation_m: 1.0601025706866348e-05
    integrator_steps: 102
  forward_sim_deviation_m: 1.0601025706866348e-05
  periodicity_residual: 3.75317332768077e-09
  dynamics_residual_N: 0.18781131426576003
  pair:
    periodicity_a_to_b: 3.75317332768077e-09
    periodicity_b_to_a: 3.4983247410025342e-09
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: 0.10000000000000005
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 4.163336342344337e-17
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_m0_10_h_p0_10
step_cost:
  total: 5053.848704501604
  torque: 4900.318494965002
  posture: 153.53020953660177
problem_key: 9313105971ac86fc
