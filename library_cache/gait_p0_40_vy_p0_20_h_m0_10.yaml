problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.2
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
iterations: 15
solve_time_s: 3.6728003099997295
dynamics_time_s: 0.8893436770085827
cost:
  total: 4429.669875481975
  torque: 4325.6004543617455
  posture: 104.06942112023034
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.998109551379031e-08
    stance_foot_height_m: 9.998116717868655e-08
    rod_closure_m: 7.757572362265819e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.8013170162826524e-07
    average_torso_yaw_rad: 2.1036127512445366e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.9685323044325658e-13
    touchdown_foot_height_m: 4.835021272242557e-14
    impact_velocity_xy_mps: 1.0903584675772682e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.551115123125783e-15
  worst_violation: 2.1036127512445366e-07
  forward_simulation:
    pelvis_deviation_m: 1.9040111141332806e-07
    swing_foot_deviation_m: 3.7913150753490514e-06
    forward_sim_deviation_m: 3.7913150753490514e-06
    integrator_steps: 109
  forward_sim_deviation_m: 3.7913150753490514e-06
  periodicity_residual: 4.2241045106194974e-09
  dynamics_residual_N: 0.08629407829324265
  pair:
    periodicity_a_to_b: 4.1475348711017546e-09
    periodicity_b_to_a: 4.2241045106194974e-09
    average_sagittal_velocity_mps: 0.4000000000000002
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 1.6653345369377348e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_20_h_m0_10
step_cost:
  total: 4356.7252360536195
  torque: 4256.071982903627
  posture: 100.65325314999268
problem_key: 53f2b4a52f2870ab
