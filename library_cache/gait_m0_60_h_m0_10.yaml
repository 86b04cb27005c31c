problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.0
  step_height_m: -0.1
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
solve_time_s: 2.157670346998202
dynamics_time_s: 0.6546435069903964
cost:
  total: 4299.716742871601
  torque: 4160.39098221874
  posture: 139.32576065286102
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.081689972358025e-06
    stance_foot_height_m: 2.081695054417798e-06
    rod_closure_m: 1.3055001524264753e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0146743577210827e-05
    average_torso_yaw_rad: 4.462501664546925e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.195587201154176e-12
    touchdown_foot_height_m: 5.58034174424904e-12
    impact_velocity_xy_mps: 5.976649175565285e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 3.552713678800501e-15
    unit_quaternion: 5.722533558127907e-12
  worst_violation: 1.0146743577210827e-05
  forward_simulation:
    pelvis_deviation_m: 1.0269686192186285e-05
    swing_foot_deviation_m: 0.00010517743293467883
    forward_sim_deviation_m: 0.00010517743293467883
    integrator_steps: 100
  forward_sim_deviation_m: 0.00010517743293467883
  periodicity_residual: 2.6402991681884203e-08
  dynamics_residual_N: 0.22652579222725322
initial_guess: warm-primal-dual
problem_key: 922343b8aefe10f5
