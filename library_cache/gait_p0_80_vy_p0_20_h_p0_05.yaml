problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.2
  step_height_m: 0.05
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
solve_time_s: 9.23454635500093
dynamics_time_s: 2.7690200259312405
cost:
  total: 4479.681841431275
  torque: 4325.473980526178
  posture: 154.2078609050956
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.9092715731066088e-06
    stance_foot_height_m: 1.2595380612101525e-06
    rod_closure_m: 2.214196603844698e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1024598394021976e-05
    average_torso_yaw_rad: 5.896981460605522e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.186974761666605e-12
    touchdown_foot_height_m: 1.3484491301340995e-12
    impact_velocity_xy_mps: 3.021805028424751e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.084821452783217e-14
  worst_violation: 1.1024598394021976e-05
  forward_simulation:
    pelvis_deviation_m: 1.0235869420578033e-05
    swing_foot_deviation_m: 3.58249020391433e-05
    forward_sim_deviation_m: 3.58249020391433e-05
    integrator_steps: 101
  forward_sim_deviation_m: 3.58249020391433e-05
  periodicity_residual: 2.920999309097283e-08
  dynamics_residual_N: 0.5241081415350557
  pair:
    periodicity_a_to_b: 2.056645032055826e-08
    periodicity_b_to_a: 2.920999309097283e-08
    average_sagittal_velocity_mps: 0.8000000000000003
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_m0_20_h_p0_05
step_cost:
  total: 4499.246209397022
  torque: 4348.694646519159
  posture: 150.5515628778627
problem_key: c4c73bf7c7e6638b
