problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.1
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
solve_time_s: 18.92054579500109
dynamics_time_s: 5.727197887987131
cost:
  total: 4583.373261259334
  torque: 4468.915884935843
  posture: 114.45737632349214
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6069512873001512e-06
    stance_foot_height_m: 1.6069548250466359e-06
    rod_closure_m: 3.427419459356429e-10
    friction_cone_N: 1.8562811261243392e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.137517112437522e-05
    average_torso_yaw_rad: 3.367178557241282e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.3525901634215516e-12
    touchdown_foot_height_m: 4.493766470048399e-13
    impact_velocity_xy_mps: 9.625633623500107e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-14
  worst_violation: 1.137517112437522e-05
  forward_simulation:
    pelvis_deviation_m: 1.788218107883795e-05
    swing_foot_deviation_m: 0.00017635152976202444
    forward_sim_deviation_m: 0.00017635152976202444
    integrator_steps: 102
  forward_sim_deviation_m: 0.00017635152976202444
  periodicity_residual: 7.468040674751819e-08
  dynamics_residual_N: 0.22525259498745598
  pair:
    periodicity_a_to_b: 6.240370131749273e-08
    periodicity_b_to_a: 7.468040674751819e-08
    average_sagittal_velocity_mps: -0.4000000000000013
    average_lateral_velocity_mps: 0.09999999999999946
    average_sagittal_velocity_error_mps: 1.27675647831893e-15
    average_lateral_velocity_error_mps: 5.412337245047638e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_m0_10_h_p0_10
step_cost:
  total: 4618.385263548667
  torque: 4499.968134717656
  posture: 118.41712883101188
problem_key: a9de2c2182c90c1c
