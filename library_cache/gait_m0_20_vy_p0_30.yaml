problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.3
  step_height_m: 0.0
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
solve_time_s: 9.467952171995421
dynamics_time_s: 2.4938280700080213
cost:
  total: 3959.3082810587653
  torque: 3859.989156863162
  posture: 99.31912419560342
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.3061563977910815e-06
    stance_foot_height_m: 4.074147431989972e-07
    rod_closure_m: 1.294524487605031e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.421979427392943e-06
    average_torso_yaw_rad: 2.914859310827267e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.7027804433341693e-11
    touchdown_foot_height_m: 1.7861753742742792e-12
    impact_velocity_xy_mps: 1.1617540263131332e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.6751044995544362e-12
  worst_violation: 8.421979427392943e-06
  forward_simulation:
    pelvis_deviation_m: 1.2074679321110931e-05
    swing_foot_deviation_m: 0.00010114344694174714
    forward_sim_deviation_m: 0.00010114344694174714
    integrator_steps: 99
  forward_sim_deviation_m: 0.00010114344694174714
  periodicity_residual: 1.8412649904764322e-08
  dynamics_residual_N: 0.19908876121545482
  pair:
    periodicity_a_to_b: 1.5434651279289113e-08
    periodicity_b_to_a: 1.8412649904764322e-08
    average_sagittal_velocity_mps: -0.19999999999999948
    average_lateral_velocity_mps: 0.2999999999999995
    average_sagittal_velocity_error_mps: 5.273559366969494e-16
    average_lateral_velocity_error_mps: 4.996003610813204e-16
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_30
step_cost:
  total: 3968.029926747424
  torque: 3870.0958663082706
  posture: 97.934060439153
problem_key: 66fa4a28c3aa4bbd
