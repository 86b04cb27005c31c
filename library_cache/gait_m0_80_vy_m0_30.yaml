problem:
  speed_mps: -0.8
  lateral_speed_mps: -0.3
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
iterations: 16
solve_time_s: 20.86277724699903
dynamics_time_s: 7.433670382037235
cost:
  total: 3962.184671791353
  torque: 3794.331569876083
  posture: 167.85310191526983
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0636778893246e-06
    stance_foot_height_m: 8.468939870359682e-07
    rod_closure_m: 1.416536887788311e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2492248008777913e-05
    average_torso_yaw_rad: 4.60561262440257e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.580305747337737e-10
    touchdown_foot_height_m: 1.466150117979126e-11
    impact_velocity_xy_mps: 5.0679460628089146e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.8609559166170584e-11
  worst_violation: 1.2492248008777913e-05
  forward_simulation:
    pelvis_deviation_m: 9.28121964798879e-06
    swing_foot_deviation_m: 0.00011711054207504904
    forward_sim_deviation_m: 0.00011711054207504904
    integrator_steps: 101
  forward_sim_deviation_m: 0.00011711054207504904
  periodicity_residual: 3.8670749438751706e-07
  dynamics_residual_N: 0.46188592238980064
  pair:
    periodicity_a_to_b: 2.29263879547581e-08
    periodicity_b_to_a: 3.8670749438751706e-07
    average_sagittal_velocity_mps: -0.7999999999999979
    average_lateral_velocity_mps: -0.2999999999999996
    average_sagittal_velocity_error_mps: 2.1094237467877974e-15
    average_lateral_velocity_error_mps: 3.885780586188048e-16
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_p0_30
step_cost:
  total: 3899.0776703885367
  torque: 3735.231706344107
  posture: 163.84596404442968
problem_key: 825d5bb34f40eba0
