problem:
  speed_mps: -0.4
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
iterations: 23
solve_time_s: 18.23677642399707
dynamics_time_s: 5.924105651982245
cost:
  total: 4583.37326129314
  torque: 4468.9158849629075
  posture: 114.45737633023239
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.5240809582438573e-06
    stance_foot_height_m: 1.4607910645419997e-06
    rod_closure_m: 3.163513895287906e-10
    friction_cone_N: 1.2594568155111938e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2216013914764692e-05
    average_torso_yaw_rad: 3.3959545583104375e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.422450250073681e-11
    touchdown_foot_height_m: 4.539132958392145e-12
    impact_velocity_xy_mps: 5.710099060252105e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.482903185973555e-14
  worst_violation: 1.2216013914764692e-05
  forward_simulation:
    pelvis_deviation_m: 2.071453459563266e-05
    swing_foot_deviation_m: 0.00017959707054812142
    forward_sim_deviation_m: 0.00017959707054812142
    integrator_steps: 101
  forward_sim_deviation_m: 0.00017959707054812142
  periodicity_residual: 7.468037632740732e-08
  dynamics_residual_N: 0.27207865751439897
  pair:
    periodicity_a_to_b: 7.468037632740732e-08
    periodicity_b_to_a: 6.240349903485765e-08
    average_sagittal_velocity_mps: -0.4000000000000012
    average_lateral_velocity_mps: -0.09999999999999946
    average_sagittal_velocity_error_mps: 1.1657341758564144e-15
    average_lateral_velocity_error_mps: 5.412337245047638e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_p0_10_h_p0_10
step_cost:
  total: 4548.361259101123
  torque: 4437.863635290359
  posture: 110.49762381076451
problem_key: 3591fa5f56b7a292
