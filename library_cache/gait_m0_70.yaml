problem:
  speed_mps: -0.7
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
solve_time_s: 1.3490318190015387
dynamics_time_s: 0.38271566999173956
cost:
  total: 3811.1874459854057
  torque: 3680.5247619356282
  posture: 130.6626840497773
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6526693929763692e-06
    stance_foot_height_m: 6.92517045909613e-07
    rod_closure_m: 1.6169277028410534e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.613979330669542e-06
    average_torso_yaw_rad: 5.307515193932622e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.269458440963734e-11
    touchdown_foot_height_m: 3.137212711834536e-12
    impact_velocity_xy_mps: 4.568723871445357e-13
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    unit_quaternion: 8.43769498715119e-15
  worst_violation: 9.613979330669542e-06
  forward_simulation:
    pelvis_deviation_m: 1.011541793844405e-05
    swing_foot_deviation_m: 0.00014221563639872441
    forward_sim_deviation_m: 0.00014221563639872441
    integrator_steps: 101
  forward_sim_deviation_m: 0.00014221563639872441
  periodicity_residual: 2.849575020391626e-08
  dynamics_residual_N: 0.38368449962247375
initial_guess: warm-primal-dual
problem_key: e0b103fc7aef97a9
