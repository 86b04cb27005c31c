problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.2
  step_height_m: -0.05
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
iterations: 41
solve_time_s: 12.624590773004456
dynamics_time_s: 3.796086222915619
cost:
  total: 4308.416808698888
  torque: 4153.247514968061
  posture: 155.16929373082746
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.62391779763671e-06
    stance_foot_height_m: 1.8750531459235664e-06
    rod_closure_m: 1.8703671944564348e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1352216137600916e-05
    average_torso_yaw_rad: 2.6803883453052624e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.017609018493033e-13
    touchdown_foot_height_m: 8.071737722659122e-13
    impact_velocity_xy_mps: 1.8962609260597674e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.796163466380676e-14
  worst_violation: 1.1352216137600916e-05
  forward_simulation:
    pelvis_deviation_m: 1.4705314903553646e-05
    swing_foot_deviation_m: 0.00016402435194428315
    forward_sim_deviation_m: 0.00016402435194428315
    integrator_steps: 101
  forward_sim_deviation_m: 0.00016402435194428315
  periodicity_residual: 1.9146926624191707e-06
  dynamics_residual_N: 0.37836721389082584
  pair:
    periodicity_a_to_b: 2.746446353674159e-08
    periodicity_b_to_a: 1.9146926624191707e-06
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: -0.19999999999999984
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_20_h_m0_05
step_cost:
  total: 4335.842369868869
  torque: 4180.902963232829
  posture: 154.93940663604042
problem_key: 0d270aac0bdc5e03
