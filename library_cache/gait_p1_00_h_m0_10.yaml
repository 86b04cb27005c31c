problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.0
  step_height_m: -0.1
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
iterations: 9
solve_time_s: 1.6718885180016514
dynamics_time_s: 0.4756692409864627
cost:
  total: 4775.190283861113
  torque: 4638.229238051068
  posture: 136.96104581004525
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.3635633180224547e-06
    stance_foot_height_m: 1.7074982337425548e-06
    rod_closure_m: 1.884858935596867e-10
    friction_cone_N: 6.058286442038361e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0583886684302611e-05
    average_torso_yaw_rad: 5.232008569455455e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.148724533948802e-10
    touchdown_foot_height_m: 1.3117798514095114e-11
    impact_velocity_xy_mps: 2.914367358552994e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.1094237467877974e-15
    unit_quaternion: 2.766009643551115e-12
  worst_violation: 1.0583886684302611e-05
  forward_simulation:
    pelvis_deviation_m: 6.525290763581695e-06
    swing_foot_deviation_m: 3.9582769603791585e-05
    forward_sim_deviation_m: 3.9582769603791585e-05
    integrator_steps: 103
  forward_sim_deviation_m: 3.9582769603791585e-05
  periodicity_residual: 2.768320372936728e-08
  dynamics_residual_N: 0.5577662835792054
initial_guess: warm-primal-dual
problem_key: 557ce37bccc6253b
