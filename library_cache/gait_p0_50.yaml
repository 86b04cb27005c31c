problem:
  speed_mps: 0.5
  lateral_speed_mps: 0.0
  step_height_m: 0.0
  step_time_s: 0.4
  num_knots: 18
  refined_end_intervals: 2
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
  lift_off_pitch_rate: true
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
iterations: 38
solve_time_s: 9.198581265998655
dynamics_time_s: 2.9035042989889916
cost:
  total: 3791.20109898763
  torque: 3667.992040573288
  posture: 123.20905841434221
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6024337048947679e-06
    stance_foot_height_m: 6.800482215199577e-07
    rod_closure_m: 1.2996881348925626e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 2.7253154541995173e-06
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.632799723706682e-06
    average_torso_yaw_rad: 4.7681518726633634e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.80559483568206e-11
    touchdown_foot_height_m: 6.331858648511712e-12
    impact_velocity_xy_mps: 2.949640531824116e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.4432899320127035e-15
    unit_quaternion: 1.0886846979474285e-11
  worst_violation: 9.632799723706682e-06
  forward_simulation:
    pelvis_deviation_m: 7.410054139435698e-06
    swing_foot_deviation_m: 3.778214493101487e-05
    forward_sim_deviation_m: 3.778214493101487e-05
    integrator_steps: 209
  forward_sim_deviation_m: 3.778214493101487e-05
  periodicity_residual: 1.71619596311956e-08
  dynamics_residual_N: 0.39292978278068524
initial_guess: warm-primal-dual
problem_key: 34aca901567a3a22
