problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.2
  step_height_m: -0.1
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
iterations: 11
solve_time_s: 2.840308451995952
dynamics_time_s: 0.6627129919579602
cost:
  total: 4449.388626630563
  torque: 4363.977940686424
  posture: 85.41068594413869
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0031915453900808e-07
    stance_foot_height_m: 7.889056238830072e-08
    rod_closure_m: 6.615141767696286e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.970627118360192e-08
    average_torso_yaw_rad: 2.2715740349821788e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.341530099140382e-12
    touchdown_foot_height_m: 3.775507684267154e-12
    impact_velocity_xy_mps: 1.680576012554058e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.5054624213917123e-13
  worst_violation: 2.2715740349821788e-07
  forward_simulation:
    pelvis_deviation_m: 1.0652969084105038e-07
    swing_foot_deviation_m: 1.5175743154047928e-06
    forward_sim_deviation_m: 1.5175743154047928e-06
    integrator_steps: 113
  forward_sim_deviation_m: 1.5175743154047928e-06
  periodicity_residual: 4.330273972730225e-09
  dynamics_residual_N: 0.03960888289432418
  pair:
    periodicity_a_to_b: 4.213125293084374e-09
    periodicity_b_to_a: 4.330273972730225e-09
    average_sagittal_velocity_mps: 0.20000000000000012
    average_lateral_velocity_mps: 0.19999999999999998
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_m0_20_h_m0_10
step_cost:
  total: 4366.623051500549
  torque: 4282.403351693536
  posture: 84.21969980701282
problem_key: fee9b8671d60ea8f
