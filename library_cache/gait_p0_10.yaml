problem:
  speed_mps: 0.1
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
iterations: 23
solve_time_s: 7.681660024001758
dynamics_time_s: 2.6007021950063063
cost:
  total: 3701.2983814614227
  torque: 3628.209542165042
  posture: 73.08883929638091
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.1356655958010284e-06
    stance_foot_height_m: 3.399043279964098e-07
    rod_closure_m: 1.2831169460270075e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.998791017236229e-06
    average_torso_yaw_rad: 2.503234734942258e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.8126132471508022e-11
    touchdown_foot_height_m: 2.428841849866359e-12
    impact_velocity_xy_mps: 1.0054151955429802e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.249000902703301e-16
    unit_quaternion: 7.553957459549565e-13
  worst_violation: 8.998791017236229e-06
  forward_simulation:
    pelvis_deviation_m: 9.604844811755813e-06
    swing_foot_deviation_m: 5.298226518142558e-05
    forward_sim_deviation_m: 5.298226518142558e-05
    integrator_steps: 224
  forward_sim_deviation_m: 5.298226518142558e-05
  periodicity_residual: 1.6306808126032024e-08
  dynamics_residual_N: 0.22996991150224133
initial_guess: warm-primal-dual
problem_key: 6d23eb1a37e8924b
