problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.0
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
iterations: 14
solve_time_s: 2.517247910000151
dynamics_time_s: 0.7574321850188426
cost:
  total: 4124.925979935866
  torque: 3990.131802409106
  posture: 134.79417752675982
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.15724364047154e-06
    stance_foot_height_m: 1.97041152813493e-06
    rod_closure_m: 1.3573386858922731e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0694789905574274e-05
    average_torso_yaw_rad: 4.999336150992347e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.8395830945472212e-11
    touchdown_foot_height_m: 1.80810921790453e-12
    impact_velocity_xy_mps: 9.025731551037808e-13
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    unit_quaternion: 7.149836278586008e-14
  worst_violation: 1.0694789905574274e-05
  forward_simulation:
    pelvis_deviation_m: 1.1523297063223168e-05
    swing_foot_deviation_m: 0.00015180081242184296
    forward_sim_deviation_m: 0.00015180081242184296
    integrator_steps: 100
  forward_sim_deviation_m: 0.00015180081242184296
  periodicity_residual: 3.335651049818367e-08
  dynamics_residual_N: 0.406210862973964
initial_guess: warm-primal-dual
problem_key: 2f800760f990628d
