problem:
  speed_mps: 0.3
  step_time_s: 0.4
  num_knots: 16
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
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
    warm_start_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 23
solve_time_s: 2.747751021000113
dynamics_time_s: 0.5476949039962165
cost:
  total: 3525.8081665633026
  torque: 3435.0551245286542
  posture: 90.7530420346482
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.73236791880394e-06
    stance_foot_height_m: 3.316642426608174e-06
    rod_closure_m: 2.192626080699256e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.717436652365521e-05
    average_torso_yaw_rad: 3.570410872299557e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.608331383256045e-13
    touchdown_foot_height_m: 5.059980212607229e-13
    impact_velocity_xy_mps: 2.539877336227292e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 8.136824547477772e-12
  worst_violation: 6.717436652365521e-05
  forward_simulation:
    pelvis_deviation_m: 0.00011951511202719749
    swing_foot_deviation_m: 0.001981772088056778
    forward_sim_deviation_m: 0.001981772088056778
    integrator_steps: 206
  forward_sim_deviation_m: 0.001981772088056778
  periodicity_residual: 2.247650954245728e-10
  dynamics_residual_N: 1.3005842495794013
initial_guess: warm-primal-dual
problem_key: 49618e52fd9f9cf9
