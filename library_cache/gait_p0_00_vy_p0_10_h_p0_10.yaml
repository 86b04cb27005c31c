problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.1
  step_height_m: 0.1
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
solve_time_s: 5.270940155998687
dynamics_time_s: 1.3236877300369088
cost:
  total: 4602.492680402867
  torque: 4527.885549269802
  posture: 74.60713113306545
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.811125257190966e-08
    stance_foot_height_m: 8.10977764040266e-08
    rod_closure_m: 1.0996281663011587e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.342904242462201e-08
    average_torso_yaw_rad: 3.42097671245079e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.4667554888217067e-11
    touchdown_foot_height_m: 1.3642142970837767e-12
    impact_velocity_xy_mps: 2.4276860266536117e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.3092638912203256e-14
  worst_violation: 3.42097671245079e-07
  forward_simulation:
    pelvis_deviation_m: 1.1925767610630614e-07
    swing_foot_deviation_m: 3.1029893355900183e-06
    forward_sim_deviation_m: 3.1029893355900183e-06
    integrator_steps: 114
  forward_sim_deviation_m: 3.1029893355900183e-06
  periodicity_residual: 3.9143071006719765e-09
  dynamics_residual_N: 0.0700599111351039
  pair:
    periodicity_a_to_b: 3.9143071006719765e-09
    periodicity_b_to_a: 3.833781958562099e-09
    average_sagittal_velocity_mps: 3.469446951953614e-17
    average_lateral_velocity_mps: 0.09999999999999998
    average_sagittal_velocity_error_mps: 3.469446951953614e-17
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_00_vy_m0_10_h_p0_10
step_cost:
  total: 4640.149129030237
  torque: 4564.996986358654
  posture: 75.15214267158375
problem_key: a98781afb47332ec
