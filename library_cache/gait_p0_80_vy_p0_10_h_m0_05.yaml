problem:
  speed_mps: 0.8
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
iterations: 12
solve_time_s: 2.904219521995401
dynamics_time_s: 0.6811361870131805
cost:
  total: 4302.878061612415
  torque: 4161.462936548447
  posture: 141.41512506396825
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.335821792625147e-07
    stance_foot_height_m: 1.1131264879282732e-07
    rod_closure_m: 6.900457982794705e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.055071987462241e-07
    average_torso_yaw_rad: 4.4013206686004114e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.5931492134002435e-12
    touchdown_foot_height_m: 5.042286033152266e-13
    impact_velocity_xy_mps: 1.034312609518584e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.681944052568724e-14
  worst_violation: 4.4013206686004114e-07
  forward_simulation:
    pelvis_deviation_m: 5.316612521596222e-07
    swing_foot_deviation_m: 1.151663820864631e-05
    forward_sim_deviation_m: 1.151663820864631e-05
    integrator_steps: 101
  forward_sim_deviation_m: 1.151663820864631e-05
  periodicity_residual: 4.478203363689204e-09
  dynamics_residual_N: 0.2557133170902386
  pair:
    periodicity_a_to_b: 4.478203363689204e-09
    periodicity_b_to_a: 4.47414238990973e-09
    average_sagittal_velocity_mps: 0.8000000000000004
    average_lateral_velocity_mps: 0.09999999999999976
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 2.498001805406602e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_80_vy_m0_10_h_m0_05
step_cost:
  total: 4273.553145954893
  torque: 4134.40848657285
  posture: 139.1446593820428
problem_key: 90608781d5e5f536
