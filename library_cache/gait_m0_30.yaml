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
    compiled: true
    exact_mu_init: 0.0001
    cold_start: touchdown_first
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
iterations: 20
solve_time_s: 2.5792335750002167
dynamics_time_s: 0.4619041199989624
cost:
  total: 3515.8735812732666
  torque: 3428.853498415988
  posture: 87.02008285727861
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0898210837551048e-05
    stance_foot_height_m: 3.5114349976120285e-06
    rod_closure_m: 2.7755597820089406e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.185892769467192e-05
    average_torso_yaw_rad: 5.821367131205357e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.209767689277375e-13
    touchdown_foot_height_m: 8.975042931069765e-13
    impact_velocity_xy_mps: 5.599031793757092e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 6.716849298982197e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.294453433331455e-11
  worst_violation: 7.185892769467192e-05
  forward_simulation:
    pelvis_deviation_m: 0.00024207345287189844
    swing_foot_deviation_m: 0.0024197068124283427
    forward_sim_deviation_m: 0.0024197068124283427
    integrator_steps: 219
  forward_sim_deviation_m: 0.0024197068124283427
  periodicity_residual: 7.992911332799224e-10
  dynamics_residual_N: 3.187731812642575
initial_guess: warm-primal-dual
problem_key: eb0731236fda6803
