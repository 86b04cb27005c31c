problem:
  speed_mps: -0.6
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
iterations: 14
solve_time_s: 7.102588606998324
dynamics_time_s: 1.9596468619565712
cost:
  total: 4252.290452765915
  torque: 4108.6483375863645
  posture: 143.64211517955016
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.359809737561113e-06
    stance_foot_height_m: 1.0321638371224573e-06
    rod_closure_m: 2.9731761497231446e-10
    friction_cone_N: 2.3036536289781837e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1256043635801698e-05
    average_torso_yaw_rad: 4.4927449687024324e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.1172769518946647e-10
    touchdown_foot_height_m: 1.0220296831064957e-11
    impact_velocity_xy_mps: 3.6417535653754385e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.727951529228449e-14
  worst_violation: 1.1256043635801698e-05
  forward_simulation:
    pelvis_deviation_m: 1.6495867522004513e-05
    swing_foot_deviation_m: 0.00019629457119061953
    forward_sim_deviation_m: 0.00019629457119061953
    integrator_steps: 99
  forward_sim_deviation_m: 0.00019629457119061953
  periodicity_residual: 1.4123338243354766e-07
  dynamics_residual_N: 0.3106823103186187
  pair:
    periodicity_a_to_b: 1.4123338243354766e-07
    periodicity_b_to_a: 2.5034237682852734e-08
    average_sagittal_velocity_mps: -0.6000000000000002
    average_lateral_velocity_mps: 0.19999999999999998
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_20_h_p0_05
step_cost:
  total: 4305.908750028332
  torque: 4158.5393171882815
  posture: 147.36943284005068
problem_key: 65742068701cc472
