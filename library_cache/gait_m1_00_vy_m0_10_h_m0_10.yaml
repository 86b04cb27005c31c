problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.1
  step_height_m: -0.1
  step_time_s: 0.4
  num_knots: 11
  refined_end_intervals: 2
  collocation: lobatto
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
    cold_start: auto
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    banded_stage_mu_init: 1.0e-07
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 13
solve_time_s: 3.19400209000014
dynamics_time_s: 0.7681306720041903
cost:
  total: 4533.35477631688
  torque: 4383.3421242932045
  posture: 150.01265202367523
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5742839859500535e-07
    stance_foot_height_m: 1.483489379255909e-07
    rod_closure_m: 1.082812728370186e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.7636881059342462e-07
    average_torso_yaw_rad: 2.638444152372986e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.563468280190135e-11
    touchdown_foot_height_m: 2.2716273306855328e-12
    impact_velocity_xy_mps: 1.4276607673835429e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.18332035678759e-13
  worst_violation: 2.638444152372986e-07
  forward_simulation:
    pelvis_deviation_m: 6.277694897303543e-08
    swing_foot_deviation_m: 4.36246601390009e-07
    forward_sim_deviation_m: 4.36246601390009e-07
    integrator_steps: 94
  forward_sim_deviation_m: 4.36246601390009e-07
  periodicity_residual: 4.077584270234524e-09
  dynamics_residual_N: 0.11198131746627915
  pair:
    periodicity_a_to_b: 4.077584270234524e-09
    periodicity_b_to_a: 3.915682555977185e-09
    average_sagittal_velocity_mps: -1.0000000000000002
    average_lateral_velocity_mps: -0.10000000000000016
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.5265566588595902e-16
initial_guess: warm-primal-dual from one step
partner: gait_m1_00_vy_p0_10_h_m0_10
step_cost:
  total: 4546.003986539933
  torque: 4396.1765493813255
  posture: 149.8274371586077
problem_key: dde15b6dda501418
