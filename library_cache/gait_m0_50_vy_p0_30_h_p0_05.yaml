problem:
  speed_mps: -0.5
  lateral_speed_mps: 0.3
  step_height_m: 0.05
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
iterations: 11
solve_time_s: 2.9077042610006174
dynamics_time_s: 0.7819349199562566
cost:
  total: 4277.9417598280215
  torque: 4130.452539922617
  posture: 147.4892199054044
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.6943103149934533e-06
    stance_foot_height_m: 1.0803872235384815e-06
    rod_closure_m: 2.9015889690953145e-10
    friction_cone_N: 1.2396746142792742e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1320475161081978e-05
    average_torso_yaw_rad: 2.556796666136022e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.7593260165817442e-11
    touchdown_foot_height_m: 2.0401458300511877e-12
    impact_velocity_xy_mps: 2.3425705819590803e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.327027459614328e-13
  worst_violation: 1.1320475161081978e-05
  forward_simulation:
    pelvis_deviation_m: 1.4531743005858808e-05
    swing_foot_deviation_m: 0.00016312230606472166
    forward_sim_deviation_m: 0.00016312230606472166
    integrator_steps: 100
  forward_sim_deviation_m: 0.00016312230606472166
  periodicity_residual: 6.150414175731811e-07
  dynamics_residual_N: 0.28498487741084944
  pair:
    periodicity_a_to_b: 6.150414175731811e-07
    periodicity_b_to_a: 5.070637376647369e-08
    average_sagittal_velocity_mps: -0.4999999999999938
    average_lateral_velocity_mps: 0.300000000000001
    average_sagittal_velocity_error_mps: 6.217248937900877e-15
    average_lateral_velocity_error_mps: 9.992007221626409e-16
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_m0_30_h_p0_05
step_cost:
  total: 4352.0279403319655
  torque: 4197.894142179704
  posture: 154.13379815226085
problem_key: aa3afd4f72096383
