problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.2
  step_height_m: 0.0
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
iterations: 16
solve_time_s: 3.832867767996504
dynamics_time_s: 0.9154867659890442
cost:
  total: 3886.6234109813095
  torque: 3742.7427427104503
  posture: 143.8806682708588
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5806792733052966e-07
    stance_foot_height_m: 1.502383982152078e-07
    rod_closure_m: 7.765932341641246e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1847095343726688e-07
    average_torso_yaw_rad: 3.996592142126165e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.9263228198150743e-13
    touchdown_foot_height_m: 1.6345258480043867e-13
    impact_velocity_xy_mps: 1.2886130259636558e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.350475700855895e-14
  worst_violation: 3.996592142126165e-07
  forward_simulation:
    pelvis_deviation_m: 9.801815577060552e-07
    swing_foot_deviation_m: 1.895830659422218e-05
    forward_sim_deviation_m: 1.895830659422218e-05
    integrator_steps: 101
  forward_sim_deviation_m: 1.895830659422218e-05
  periodicity_residual: 4.362699312920881e-09
  dynamics_residual_N: 0.2109405074656916
  pair:
    periodicity_a_to_b: 4.33635749530481e-09
    periodicity_b_to_a: 4.362699312920881e-09
    average_sagittal_velocity_mps: 0.5999999999999994
    average_lateral_velocity_mps: 0.19999999999999996
    average_sagittal_velocity_error_mps: 5.551115123125783e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_m0_20
step_cost:
  total: 3897.561843696111
  torque: 3756.6458711386153
  posture: 140.91597255749568
problem_key: 4477da3e77a6e1a1
