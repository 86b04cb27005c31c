problem:
  speed_mps: -0.9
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
iterations: 14
solve_time_s: 3.878643200005172
dynamics_time_s: 1.3957344440277666
cost:
  total: 3949.858275945399
  torque: 3818.446225742389
  posture: 131.41205020301
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.001892552241924e-06
    stance_foot_height_m: 1.3619382355847809e-06
    rod_closure_m: 1.8025181347525177e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.846021515584604e-06
    average_torso_yaw_rad: 4.1325373210032365e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.709204917140523e-10
    touchdown_foot_height_m: 2.62618329860409e-11
    impact_velocity_xy_mps: 1.8732439210911167e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 9.992007221626409e-16
    unit_quaternion: 8.186784583585904e-13
  worst_violation: 9.846021515584604e-06
  forward_simulation:
    pelvis_deviation_m: 1.1475695303616394e-05
    swing_foot_deviation_m: 0.00016547169097069506
    forward_sim_deviation_m: 0.00016547169097069506
    integrator_steps: 104
  forward_sim_deviation_m: 0.00016547169097069506
  periodicity_residual: 4.605221221032352e-08
  dynamics_residual_N: 0.48258036447258235
initial_guess: warm-primal-dual
problem_key: dd7a95af6fa76aa7
