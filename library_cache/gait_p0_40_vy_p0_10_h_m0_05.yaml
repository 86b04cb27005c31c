problem:
  speed_mps: 0.4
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
iterations: 15
solve_time_s: 11.194821299999603
dynamics_time_s: 3.219272608992469
cost:
  total: 4077.666202210742
  torque: 3965.8832728941406
  posture: 111.7829293166013
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.826861524736878e-06
    stance_foot_height_m: 6.397892851409126e-07
    rod_closure_m: 9.967060510263082e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.358951336889524e-06
    average_torso_yaw_rad: 2.982527869409323e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.456949074594758e-11
    touchdown_foot_height_m: 6.0209268126776294e-12
    impact_velocity_xy_mps: 4.086897209543139e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.9612757518625585e-11
  worst_violation: 9.358951336889524e-06
  forward_simulation:
    pelvis_deviation_m: 4.562796352353674e-06
    swing_foot_deviation_m: 3.074316213329138e-05
    forward_sim_deviation_m: 3.074316213329138e-05
    integrator_steps: 101
  forward_sim_deviation_m: 3.074316213329138e-05
  periodicity_residual: 2.4099999329507682e-08
  dynamics_residual_N: 0.298188599991704
  pair:
    periodicity_a_to_b: 2.0277728496331804e-08
    periodicity_b_to_a: 2.4099999329507682e-08
    average_sagittal_velocity_mps: 0.40000000000001357
    average_lateral_velocity_mps: 0.09999999999999072
    average_sagittal_velocity_error_mps: 1.354472090042691e-14
    average_lateral_velocity_error_mps: 9.284240043427872e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_m0_10_h_m0_05
step_cost:
  total: 4038.9361730876794
  torque: 3930.6992359632595
  posture: 108.2369371244197
problem_key: 3bdb2655d2363b60
