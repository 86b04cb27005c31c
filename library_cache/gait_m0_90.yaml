problem:
  speed_mps: -0.9
  step_time_s: 0.4
  num_knots: 16
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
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
    warm_start_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 17
solve_time_s: 2.242738774999907
dynamics_time_s: 0.4298087130005115
cost:
  total: 3849.2110844172166
  torque: 3733.1584133123315
  posture: 116.05267110488514
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.337759080206115e-05
    stance_foot_height_m: 8.43598102882176e-06
    rod_closure_m: 7.464440177074039e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 5.514916038346085e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.334170856871724e-05
    average_torso_yaw_rad: 1.04023224635659e-06
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.1129496905499906e-13
    touchdown_foot_height_m: 6.44061193266765e-13
    impact_velocity_xy_mps: 7.351930609439394e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.9810819651411293e-12
  worst_violation: 7.334170856871724e-05
  forward_simulation:
    pelvis_deviation_m: 0.00015040687778239824
    swing_foot_deviation_m: 0.0019304387627295165
    forward_sim_deviation_m: 0.0019304387627295165
    integrator_steps: 222
  forward_sim_deviation_m: 0.0019304387627295165
  periodicity_residual: 7.596723250458126e-11
  dynamics_residual_N: 4.0652292368467045
initial_guess: warm-primal-dual
problem_key: ac1bff7bf31ff3b8
