problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.2
  step_height_m: -0.1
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
solve_time_s: 6.084679412997502
dynamics_time_s: 1.3434876480023377
cost:
  total: 4320.168872665588
  torque: 4216.507509967736
  posture: 103.66136269785129
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3361685859136774e-07
    stance_foot_height_m: 1.1422596386811978e-07
    rod_closure_m: 7.318734507322233e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.8310532499242335e-07
    average_torso_yaw_rad: 2.9325016917157096e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.4161594518643935e-11
    touchdown_foot_height_m: 3.31434879541348e-12
    impact_velocity_xy_mps: 1.7915533639945025e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.084199562408685e-13
  worst_violation: 2.9325016917157096e-07
  forward_simulation:
    pelvis_deviation_m: 1.9253451488926623e-07
    swing_foot_deviation_m: 1.2233807933222572e-06
    forward_sim_deviation_m: 1.2233807933222572e-06
    integrator_steps: 104
  forward_sim_deviation_m: 1.2233807933222572e-06
  periodicity_residual: 4.105782214214315e-09
  dynamics_residual_N: 0.0628288021171386
  pair:
    periodicity_a_to_b: 4.105782214214315e-09
    periodicity_b_to_a: 3.873172560453497e-09
    average_sagittal_velocity_mps: -0.40000000000000074
    average_lateral_velocity_mps: -0.20000000000000007
    average_sagittal_velocity_error_mps: 7.216449660063518e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_20_h_m0_10
step_cost:
  total: 4371.82967447068
  torque: 4267.2213986581655
  posture: 104.60827581251442
problem_key: cea817db2749f3e0
