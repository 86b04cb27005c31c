problem:
  speed_mps: -0.3
  step_time_s: 0.4
  num_knots: 16
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
  stance_width_m: 0.27
  solver:
    name: ipopt
    hessian: exact
    exact_mu_init: 0.0001
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 19
solve_time_s: 6.359735915999863
dynamics_time_s: 3.6353549370041947
cost:
  total: 3527.882235294501
  torque: 3442.4991916068248
  posture: 85.3830436876761
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3492843738541205e-05
    stance_foot_height_m: 3.5370993309649656e-06
    rod_closure_m: 2.9181157490398846e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.368560358495186e-05
    average_torso_yaw_rad: 6.627976257341395e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.2716514455724433e-13
    touchdown_foot_height_m: 3.6279312887188553e-13
    impact_velocity_xy_mps: 1.4818879456868217e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 6.24078566602293e-12
  worst_violation: 8.368560358495186e-05
  forward_simulation:
    pelvis_deviation_m: 0.00030772919938147804
    swing_foot_deviation_m: 0.003072006130054821
    forward_sim_deviation_m: 0.003072006130054821
    integrator_steps: 188
  forward_sim_deviation_m: 0.003072006130054821
  periodicity_residual: 2.4147744914770897e-10
  dynamics_residual_N: 3.6023276155865247
initial_guess: warm-primal-dual
problem_key: 147b90e0f5412850
