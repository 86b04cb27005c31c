problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.1
  step_height_m: -0.05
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
iterations: 14
solve_time_s: 4.688008005003212
dynamics_time_s: 1.1110184049975942
cost:
  total: 4271.262427480129
  torque: 4128.936360375303
  posture: 142.3260671048264
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7147990138272062e-07
    stance_foot_height_m: 1.7148112831100182e-07
    rod_closure_m: 8.438960641399262e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.750976012582408e-07
    average_torso_yaw_rad: 3.0541836613159207e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.2096496626428314e-11
    touchdown_foot_height_m: 2.2968363322384278e-12
    impact_velocity_xy_mps: 1.7513504535493496e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.532107773982716e-13
  worst_violation: 3.0541836613159207e-07
  forward_simulation:
    pelvis_deviation_m: 7.667777834771541e-08
    swing_foot_deviation_m: 5.089438972519273e-07
    forward_sim_deviation_m: 5.089438972519273e-07
    integrator_steps: 92
  forward_sim_deviation_m: 5.089438972519273e-07
  periodicity_residual: 4.164255273941819e-09
  dynamics_residual_N: 0.11875798227831602
  pair:
    periodicity_a_to_b: 4.164255273941819e-09
    periodicity_b_to_a: 4.006858733696106e-09
    average_sagittal_velocity_mps: -1.0000000000000004
    average_lateral_velocity_mps: -0.09999999999999981
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 1.942890293094024e-16
initial_guess: warm-primal-dual from one step
partner: gait_m1_00_vy_p0_10_h_m0_05
step_cost:
  total: 4284.098949918731
  torque: 4142.01437195316
  posture: 142.08457796557107
problem_key: e4ebd1e362759b07
