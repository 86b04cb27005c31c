problem:
  speed_mps: 0.4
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
iterations: 13
solve_time_s: 1.4038770680053858
dynamics_time_s: 0.40136678997805575
cost:
  total: 3744.9665562006257
  torque: 3626.4800271742397
  posture: 118.48652902638618
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6236650970669064e-06
    stance_foot_height_m: 5.661239268622831e-07
    rod_closure_m: 1.347872924384319e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.680710398750551e-06
    average_torso_yaw_rad: 4.212246872733593e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.249712114736448e-11
    touchdown_foot_height_m: 1.7631215931679378e-11
    impact_velocity_xy_mps: 8.61992144329804e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 7.827072323607354e-15
    unit_quaternion: 3.687494753989995e-12
  worst_violation: 9.680710398750551e-06
  forward_simulation:
    pelvis_deviation_m: 7.212556902882087e-06
    swing_foot_deviation_m: 3.693323365548857e-05
    forward_sim_deviation_m: 3.693323365548857e-05
    integrator_steps: 100
  forward_sim_deviation_m: 3.693323365548857e-05
  periodicity_residual: 2.085975880916635e-08
  dynamics_residual_N: 0.3387703586931803
initial_guess: warm-primal-dual
problem_key: 9dc4b57bcdeaf1ec
