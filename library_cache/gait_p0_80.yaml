problem:
  speed_mps: 0.8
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
iterations: 39
solve_time_s: 8.908797772997787
dynamics_time_s: 2.680892772965308
cost:
  total: 4000.243891255342
  torque: 3870.3341755074784
  posture: 129.9097157478637
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.1394666265342477e-06
    stance_foot_height_m: 1.0424521282026422e-06
    rod_closure_m: 1.2577250352308056e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 4.851773187336539e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.517074868765283e-06
    average_torso_yaw_rad: 5.903254251410101e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.230646191372999e-10
    touchdown_foot_height_m: 1.35292541059151e-11
    impact_velocity_xy_mps: 2.3305979542087574e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    unit_quaternion: 3.219646771412954e-14
  worst_violation: 4.851773187336539e-05
  forward_simulation:
    pelvis_deviation_m: 8.104414788245808e-06
    swing_foot_deviation_m: 4.5126354877901406e-05
    forward_sim_deviation_m: 4.5126354877901406e-05
    integrator_steps: 201
  forward_sim_deviation_m: 4.5126354877901406e-05
  periodicity_residual: 1.761617252071801e-08
  dynamics_residual_N: 0.5358208026110365
initial_guess: warm-primal-dual
problem_key: 26fb58e7778bc2ad
