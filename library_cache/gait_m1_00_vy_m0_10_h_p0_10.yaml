problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.1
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
iterations: 45
solve_time_s: 30.61947282300389
dynamics_time_s: 9.08658993604331
cost:
  total: 4912.144481695108
  torque: 4777.70523476513
  posture: 134.43924692997751
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.6921033430410413e-06
    stance_foot_height_m: 2.6921130305765373e-06
    rod_closure_m: 3.883713350916196e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.666904119760658e-05
    average_torso_yaw_rad: 2.3347188012642732e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.6768746074304295e-13
    touchdown_foot_height_m: 6.315503675580203e-13
    impact_velocity_xy_mps: 3.5016434196677437e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.397282455352979e-14
  worst_violation: 1.666904119760658e-05
  forward_simulation:
    pelvis_deviation_m: 2.8539146540800696e-05
    swing_foot_deviation_m: 0.0003222735962522215
    forward_sim_deviation_m: 0.0003222735962522215
    integrator_steps: 105
  forward_sim_deviation_m: 0.0003222735962522215
  periodicity_residual: 1.927879270335886e-06
  dynamics_residual_N: 0.38599465137949807
  pair:
    periodicity_a_to_b: 4.313820478607511e-08
    periodicity_b_to_a: 1.927879270335886e-06
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: -0.09999999999999984
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual from one step
partner: gait_m1_00_vy_p0_10_h_p0_10
step_cost:
  total: 4881.223957512905
  torque: 4749.135814621465
  posture: 132.08814289144019
problem_key: 772c5a8abd0e5c77
