problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.3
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
iterations: 26
solve_time_s: 19.165286837000167
dynamics_time_s: 5.226806671940722
cost:
  total: 4563.6067638209115
  torque: 4392.97770519724
  posture: 170.62905862367307
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.3084513290083652e-06
    stance_foot_height_m: 1.9214783008730807e-06
    rod_closure_m: 2.372995133725908e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.6499847941223176e-05
    average_torso_yaw_rad: 1.920639265847162e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0722891458209121e-11
    touchdown_foot_height_m: 1.7479351299698465e-12
    impact_velocity_xy_mps: 6.545874953189923e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0436096431476471e-14
  worst_violation: 1.6499847941223176e-05
  forward_simulation:
    pelvis_deviation_m: 1.7192724053372364e-05
    swing_foot_deviation_m: 0.00019353330287156273
    forward_sim_deviation_m: 0.00019353330287156273
    integrator_steps: 105
  forward_sim_deviation_m: 0.00019353330287156273
  periodicity_residual: 1.5979845970903739e-06
  dynamics_residual_N: 0.45374649456428173
  pair:
    periodicity_a_to_b: 2.545367239203955e-08
    periodicity_b_to_a: 1.5979845970903739e-06
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: -0.2999999999999993
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 6.661338147750939e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_30_h_p0_05
step_cost:
  total: 4476.442733447321
  torque: 4312.197380800807
  posture: 164.2453526465144
problem_key: 7bb64bf18210cd27
