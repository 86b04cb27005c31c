problem:
  speed_mps: -0.6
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
iterations: 13
solve_time_s: 11.086213759997918
dynamics_time_s: 3.305285963950155
cost:
  total: 4649.382416995248
  torque: 4516.010519457688
  posture: 133.3718975375594
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.3766325384366738e-06
    stance_foot_height_m: 1.8548360876669001e-06
    rod_closure_m: 3.4649794145025226e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4132454027149007e-05
    average_torso_yaw_rad: 5.075371191208414e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.161518490817801e-11
    touchdown_foot_height_m: 3.585631791480637e-12
    impact_velocity_xy_mps: 1.2122969295091934e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.257216966787382e-13
  worst_violation: 1.4132454027149007e-05
  forward_simulation:
    pelvis_deviation_m: 2.1819138015501794e-05
    swing_foot_deviation_m: 0.00022922836886868765
    forward_sim_deviation_m: 0.00022922836886868765
    integrator_steps: 102
  forward_sim_deviation_m: 0.00022922836886868765
  periodicity_residual: 6.345176317701373e-08
  dynamics_residual_N: 0.3610125161269586
  pair:
    periodicity_a_to_b: 2.547779365258407e-08
    periodicity_b_to_a: 6.345176317701373e-08
    average_sagittal_velocity_mps: -0.599999999999998
    average_lateral_velocity_mps: -0.10000000000000137
    average_sagittal_velocity_error_mps: 1.9984014443252818e-15
    average_lateral_velocity_error_mps: 1.3600232051658168e-15
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_p0_10_h_p0_10
step_cost:
  total: 4619.79921046455
  torque: 4488.7877904653815
  posture: 131.01141999916868
problem_key: d7f75d7721ba8c58
