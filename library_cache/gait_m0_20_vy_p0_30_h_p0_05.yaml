problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.3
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
iterations: 10
solve_time_s: 7.07281306200457
dynamics_time_s: 2.0083250729730935
cost:
  total: 4393.350831303067
  torque: 4284.6211872409785
  posture: 108.72964406208764
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.6270819699775183e-06
    stance_foot_height_m: 7.380758998837278e-07
    rod_closure_m: 2.2044832626022526e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1242471969371144e-05
    average_torso_yaw_rad: 3.2402591126304975e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.096598300551572e-12
    touchdown_foot_height_m: 6.821002096479845e-13
    impact_velocity_xy_mps: 3.717781291157074e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.440892098500626e-16
  worst_violation: 1.1242471969371144e-05
  forward_simulation:
    pelvis_deviation_m: 1.6296361231958274e-05
    swing_foot_deviation_m: 0.0001564095864950472
    forward_sim_deviation_m: 0.0001564095864950472
    integrator_steps: 100
  forward_sim_deviation_m: 0.0001564095864950472
  periodicity_residual: 1.7474879654422182e-08
  dynamics_residual_N: 0.20296914889313022
  pair:
    periodicity_a_to_b: 1.5485061344300277e-08
    periodicity_b_to_a: 1.7474879654422182e-08
    average_sagittal_velocity_mps: -0.20000000000000007
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 5.551115123125783e-17
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_30_h_p0_05
step_cost:
  total: 4558.611545452797
  torque: 4449.263790692587
  posture: 109.34775476021036
problem_key: b52d1374383a048b
