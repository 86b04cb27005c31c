problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.3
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
iterations: 33
solve_time_s: 35.74201422499755
dynamics_time_s: 9.78583018106292
cost:
  total: 4988.396337939026
  torque: 4814.314496169656
  posture: 174.08184176937036
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.8630179275828125e-06
    stance_foot_height_m: 3.3980540867159514e-06
    rod_closure_m: 5.153917292943788e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.7337667536226538e-05
    average_torso_yaw_rad: 1.8128801316900922e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.5381557627933936e-10
    touchdown_foot_height_m: 1.5472040315600566e-11
    impact_velocity_xy_mps: 7.313261107810831e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.0531133177191805e-13
  worst_violation: 1.7337667536226538e-05
  forward_simulation:
    pelvis_deviation_m: 2.9843516971201408e-05
    swing_foot_deviation_m: 0.00042327406156349097
    forward_sim_deviation_m: 0.00042327406156349097
    integrator_steps: 102
  forward_sim_deviation_m: 0.00042327406156349097
  periodicity_residual: 5.032384621461716e-06
  dynamics_residual_N: 0.5574050491970155
  pair:
    periodicity_a_to_b: 5.032384621461716e-06
    periodicity_b_to_a: 2.7160459881159227e-08
    average_sagittal_velocity_mps: -0.9999999999999998
    average_lateral_velocity_mps: 0.29999999999999977
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.220446049250313e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_m0_30_h_p0_10
step_cost:
  total: 5078.299089509585
  torque: 4897.046898536865
  posture: 181.25219097272043
problem_key: 7658d860e3b86ccc
