problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.1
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
iterations: 13
solve_time_s: 5.442956915998366
dynamics_time_s: 1.2631434469876694
cost:
  total: 4045.259668495004
  torque: 3974.91926308264
  posture: 70.34040541236347
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0584838609772884e-07
    stance_foot_height_m: 5.9285841416678586e-08
    rod_closure_m: 3.9740322144155016e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.322821291971232e-08
    average_torso_yaw_rad: 2.3583931943905057e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.904565613282547e-11
    touchdown_foot_height_m: 4.65647659320112e-12
    impact_velocity_xy_mps: 1.3222428360548655e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.6629367034256575e-15
  worst_violation: 2.3583931943905057e-07
  forward_simulation:
    pelvis_deviation_m: 1.2825685240642242e-07
    swing_foot_deviation_m: 1.2497288943431117e-06
    forward_sim_deviation_m: 1.2497288943431117e-06
    integrator_steps: 110
  forward_sim_deviation_m: 1.2497288943431117e-06
  periodicity_residual: 4.29506513688338e-09
  dynamics_residual_N: 0.034789905180167224
  pair:
    periodicity_a_to_b: 4.29506513688338e-09
    periodicity_b_to_a: 4.223093597044425e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: -0.10000000000000002
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_00_vy_p0_10_h_m0_05
step_cost:
  total: 4082.1627050185657
  torque: 4011.0822931047305
  posture: 71.08041191383523
problem_key: 3ba2542c67c5a1f4
