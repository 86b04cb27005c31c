problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.2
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
iterations: 9
solve_time_s: 7.0278136230044765
dynamics_time_s: 1.9710046030158992
cost:
  total: 4114.685984933854
  torque: 4034.403943213911
  posture: 80.28204171994369
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.5563560500790894e-06
    stance_foot_height_m: 7.854474785157217e-07
    rod_closure_m: 1.1782319564446198e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.145769098388447e-06
    average_torso_yaw_rad: 2.884537361297042e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.967736616354784e-12
    touchdown_foot_height_m: 4.419589694215631e-13
    impact_velocity_xy_mps: 5.515726764215856e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.3100631690576847e-14
  worst_violation: 9.145769098388447e-06
  forward_simulation:
    pelvis_deviation_m: 1.095674603983375e-05
    swing_foot_deviation_m: 0.00010715239528672731
    forward_sim_deviation_m: 0.00010715239528672731
    integrator_steps: 100
  forward_sim_deviation_m: 0.00010715239528672731
  periodicity_residual: 1.6930044421936685e-08
  dynamics_residual_N: 0.11721805308441091
  pair:
    periodicity_a_to_b: 1.6930044421936685e-08
    periodicity_b_to_a: 1.4587815698463569e-08
    average_sagittal_velocity_mps: -0.19999999999999998
    average_lateral_velocity_mps: -0.20000000000000007
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_p0_20_h_m0_05
step_cost:
  total: 4198.873765438886
  torque: 4116.252112222513
  posture: 82.6216532163735
problem_key: bbd2e9a52547761c
