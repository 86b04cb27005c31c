problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.1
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
iterations: 10
solve_time_s: 5.65025277499808
dynamics_time_s: 1.5734893080152688
cost:
  total: 4199.586550103074
  torque: 4061.2748923081335
  posture: 138.3116577949399
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.558620050677196e-06
    stance_foot_height_m: 1.1825813016758113e-06
    rod_closure_m: 1.5042245227192552e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.651126124343579e-06
    average_torso_yaw_rad: 6.464109346513043e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.0607406173263274e-10
    touchdown_foot_height_m: 2.3258485415400543e-11
    impact_velocity_xy_mps: 3.7690117693500724e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.228484312169712e-12
  worst_violation: 9.651126124343579e-06
  forward_simulation:
    pelvis_deviation_m: 8.269559462484877e-06
    swing_foot_deviation_m: 4.10189008233688e-05
    forward_sim_deviation_m: 4.10189008233688e-05
    integrator_steps: 102
  forward_sim_deviation_m: 4.10189008233688e-05
  periodicity_residual: 2.528930087564163e-08
  dynamics_residual_N: 0.622574949326788
  pair:
    periodicity_a_to_b: 2.299355372770151e-08
    periodicity_b_to_a: 2.528930087564163e-08
    average_sagittal_velocity_mps: 1.0000000000000009
    average_lateral_velocity_mps: 0.10000000000000034
    average_sagittal_velocity_error_mps: 8.881784197001252e-16
    average_lateral_velocity_error_mps: 3.3306690738754696e-16
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_m0_10
step_cost:
  total: 4209.818894715156
  torque: 4072.8913587713437
  posture: 136.92753594381176
problem_key: 7e45f8c3d7e27bad
