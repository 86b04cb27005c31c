problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.0
  step_height_m: 0.1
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
iterations: 12
solve_time_s: 1.6790663689971552
dynamics_time_s: 0.511649613006739
cost:
  total: 4556.844467274827
  torque: 4458.418031057219
  posture: 98.42643621760845
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.420449227637295e-08
    stance_foot_height_m: 8.048899975687807e-08
    rod_closure_m: 1.1026746182807301e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2043391760160178e-07
    average_torso_yaw_rad: 3.366432306008138e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2337143646009264e-11
    touchdown_foot_height_m: 1.1783490849737177e-12
    impact_velocity_xy_mps: 1.718984590087791e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    unit_quaternion: 6.661338147750939e-16
  worst_violation: 3.366432306008138e-07
  forward_simulation:
    pelvis_deviation_m: 1.7138721363544658e-07
    swing_foot_deviation_m: 3.4030193800655293e-06
    forward_sim_deviation_m: 3.4030193800655293e-06
    integrator_steps: 112
  forward_sim_deviation_m: 3.4030193800655293e-06
  periodicity_residual: 3.8098137977726765e-09
  dynamics_residual_N: 0.07500197884246518
initial_guess: warm-primal-dual
problem_key: 9077e2b1006da6a7
