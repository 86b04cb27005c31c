problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.3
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
iterations: 14
solve_time_s: 7.635891786994762
dynamics_time_s: 2.38651300498168
cost:
  total: 4858.751550178898
  torque: 4679.047650307248
  posture: 179.70389987164953
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.192887332095773e-06
    stance_foot_height_m: 1.8890664562620785e-06
    rod_closure_m: 2.083970773725241e-10
    friction_cone_N: 1.2711949151951764e-06
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0274489562510758e-05
    average_torso_yaw_rad: 5.064084732542967e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.5760289239196589e-10
    touchdown_foot_height_m: 1.6185774942556463e-11
    impact_velocity_xy_mps: 1.3860829151113307e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.567634910770721e-13
  worst_violation: 1.0274489562510758e-05
  forward_simulation:
    pelvis_deviation_m: 9.00921481576759e-06
    swing_foot_deviation_m: 7.776272201724981e-05
    forward_sim_deviation_m: 7.776272201724981e-05
    integrator_steps: 103
  forward_sim_deviation_m: 7.776272201724981e-05
  periodicity_residual: 3.746431076478984e-08
  dynamics_residual_N: 0.5530954302470903
  pair:
    periodicity_a_to_b: 3.746431076478984e-08
    periodicity_b_to_a: 2.156234080175068e-08
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: -0.30000000000000004
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_30_h_m0_10
step_cost:
  total: 4948.798105918842
  torque: 4760.207055877808
  posture: 188.59105004103418
problem_key: 3616ab9d4ed1ebba
