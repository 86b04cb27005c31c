problem:
  speed_mps: 0.5
  lateral_speed_mps: 0.2
  step_height_m: 0.0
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
iterations: 25
solve_time_s: 5.533029322999937
dynamics_time_s: 1.2555721590324538
cost:
  total: 3832.41067286434
  torque: 3695.3291574563746
  posture: 137.0815154079657
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.247176354274293e-07
    stance_foot_height_m: 1.1261549877350507e-07
    rod_closure_m: 6.369405003425754e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.7443840961111515e-07
    average_torso_yaw_rad: 3.134170926326167e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.926464717091949e-14
    touchdown_foot_height_m: 1.9855644906030534e-13
    impact_velocity_xy_mps: 9.961547212111732e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.614531393253856e-14
  worst_violation: 3.134170926326167e-07
  forward_simulation:
    pelvis_deviation_m: 6.007574591783112e-07
    swing_foot_deviation_m: 1.3243001939182698e-05
    forward_sim_deviation_m: 1.3243001939182698e-05
    integrator_steps: 103
  forward_sim_deviation_m: 1.3243001939182698e-05
  periodicity_residual: 4.311996537609275e-09
  dynamics_residual_N: 0.16506516900344081
  pair:
    periodicity_a_to_b: 4.255544361342345e-09
    periodicity_b_to_a: 4.311996537609275e-09
    average_sagittal_velocity_mps: 0.4999999999999997
    average_lateral_velocity_mps: 0.2000000000000001
    average_sagittal_velocity_error_mps: 2.7755575615628914e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_m0_20
step_cost:
  total: 3839.4763621316706
  torque: 3706.362138789594
  posture: 133.11422334207631
problem_key: 8ab1987e6ccbb602
