problem:
  speed_mps: -0.1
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
iterations: 12
solve_time_s: 1.7142292499993346
dynamics_time_s: 0.4756143910199171
cost:
  total: 3685.851749544754
  torque: 3613.2259235307006
  posture: 72.6258260140534
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.78987896008731e-06
    stance_foot_height_m: 2.7330982736717413e-07
    rod_closure_m: 1.281883488246649e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.894265876160489e-06
    average_torso_yaw_rad: 2.6087222246450243e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.5217949128043837e-10
    touchdown_foot_height_m: 2.2675451794018642e-11
    impact_velocity_xy_mps: 1.0841272324313422e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 3.608224830031759e-16
    unit_quaternion: 1.2212453270876722e-12
  worst_violation: 8.894265876160489e-06
  forward_simulation:
    pelvis_deviation_m: 1.0077983938794031e-05
    swing_foot_deviation_m: 6.491285569582091e-05
    forward_sim_deviation_m: 6.491285569582091e-05
    integrator_steps: 99
  forward_sim_deviation_m: 6.491285569582091e-05
  periodicity_residual: 2.549620864433777e-07
  dynamics_residual_N: 0.17672625764036276
initial_guess: warm-primal-dual
problem_key: 52a377e271e7c0b3
