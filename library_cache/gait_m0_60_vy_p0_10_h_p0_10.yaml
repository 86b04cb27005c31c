problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.1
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
iterations: 14
solve_time_s: 6.139307361001556
dynamics_time_s: 1.380077745001472
cost:
  total: 4636.324380729985
  torque: 4502.461242088268
  posture: 133.8631386417166
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2123583234546764e-07
    stance_foot_height_m: 1.1150170877577414e-07
    rod_closure_m: 1.323091636251661e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3126613827264318e-07
    average_torso_yaw_rad: 4.958795131975021e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.885340021414494e-11
    touchdown_foot_height_m: 2.6675328612668636e-12
    impact_velocity_xy_mps: 1.3672489355964768e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.574918139293004e-14
  worst_violation: 4.958795131975021e-07
  forward_simulation:
    pelvis_deviation_m: 1.436605892004781e-07
    swing_foot_deviation_m: 3.605951252129661e-06
    forward_sim_deviation_m: 3.605951252129661e-06
    integrator_steps: 114
  forward_sim_deviation_m: 3.605951252129661e-06
  periodicity_residual: 3.872478782085409e-09
  dynamics_residual_N: 0.09292620026437959
  pair:
    periodicity_a_to_b: 3.831424733036215e-09
    periodicity_b_to_a: 3.872478782085409e-09
    average_sagittal_velocity_mps: -0.5999999999999996
    average_lateral_velocity_mps: 0.1000000000000002
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 1.942890293094024e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_m0_10_h_p0_10
step_cost:
  total: 4666.934461712775
  torque: 4530.217627231778
  posture: 136.71683448099682
problem_key: 20b3dbd787ddf3d8
