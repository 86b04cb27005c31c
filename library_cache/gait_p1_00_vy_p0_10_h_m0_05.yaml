problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.1
  step_height_m: -0.05
  step_time_s: 0.4
  num_knots: 11
  refined_end_intervals: 2
  collocation: lobatto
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
    cold_start: auto
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    banded_stage_mu_init: 1.0e-07
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 14
solve_time_s: 3.633486433995131
dynamics_time_s: 0.8184537159831962
cost:
  total: 4469.117689089779
  torque: 4325.671353171323
  posture: 143.44633591845573
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5270953294954648e-07
    stance_foot_height_m: 1.201218749122268e-07
    rod_closure_m: 8.381728644479836e-11
    friction_cone_N: 2.13267668074185e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.724176580884359e-07
    average_torso_yaw_rad: 4.797844322399283e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.7692920097559628e-11
    touchdown_foot_height_m: 1.9539855844463716e-12
    impact_velocity_xy_mps: 1.2673255240375214e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.1455727739503345e-13
  worst_violation: 4.797844322399283e-07
  forward_simulation:
    pelvis_deviation_m: 3.7996310334068126e-07
    swing_foot_deviation_m: 3.3032937052185656e-06
    forward_sim_deviation_m: 3.3032937052185656e-06
    integrator_steps: 102
  forward_sim_deviation_m: 3.3032937052185656e-06
  periodicity_residual: 4.519004281888783e-09
  dynamics_residual_N: 0.15292944383326024
  pair:
    periodicity_a_to_b: 4.519004281888783e-09
    periodicity_b_to_a: 4.5015728922237486e-09
    average_sagittal_velocity_mps: 0.9999999999999998
    average_lateral_velocity_mps: 0.10000000000000048
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 4.718447854656915e-16
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_m0_10_h_m0_05
step_cost:
  total: 4438.87186581553
  torque: 4297.838861835649
  posture: 141.0330039798806
problem_key: 21f2dd555de8f293
