problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.3
  step_height_m: 0.1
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
iterations: 7
solve_time_s: 3.5973847639979795
dynamics_time_s: 0.8875837080267956
cost:
  total: 4861.907808921021
  torque: 4741.109063159891
  posture: 120.79874576113005
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.888548882945541e-06
    stance_foot_height_m: 1.3301699394938082e-06
    rod_closure_m: 2.960338640889404e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.581246915843147e-05
    average_torso_yaw_rad: 3.929210525086685e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.9210138124274264e-11
    touchdown_foot_height_m: 2.1361107327422246e-12
    impact_velocity_xy_mps: 2.0803591054691095e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.7755575615628914e-14
  worst_violation: 1.581246915843147e-05
  forward_simulation:
    pelvis_deviation_m: 1.941313993274163e-05
    swing_foot_deviation_m: 0.00018000203304704732
    forward_sim_deviation_m: 0.00018000203304704732
    integrator_steps: 102
  forward_sim_deviation_m: 0.00018000203304704732
  periodicity_residual: 1.699270368860084e-08
  dynamics_residual_N: 0.2039093279657891
  pair:
    periodicity_a_to_b: 1.5583066836910575e-08
    periodicity_b_to_a: 1.699270368860084e-08
    average_sagittal_velocity_mps: 1.0408340855860843e-16
    average_lateral_velocity_mps: 0.30000000000000004
    average_sagittal_velocity_error_mps: 1.0408340855860843e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_m0_30_h_p0_10
step_cost:
  total: 5043.832508209502
  torque: 4921.869459674912
  posture: 121.96304853458923
problem_key: 4cc71c8e8374d463
