problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.3
  step_height_m: 0.05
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
iterations: 20
solve_time_s: 8.911148929000774
dynamics_time_s: 2.3228306880264427
cost:
  total: 4356.870455149321
  torque: 4247.4456333941835
  posture: 109.42482175513757
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.363564268920598e-08
    stance_foot_height_m: 5.722819001324764e-08
    rod_closure_m: 6.26172447226736e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 4.990197043037753e-08
    average_torso_yaw_rad: 3.339388013058305e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.8733370667611525e-11
    touchdown_foot_height_m: 3.4396374637424287e-12
    impact_velocity_xy_mps: 9.625453971200126e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.3766765505351941e-14
  worst_violation: 3.339388013058305e-07
  forward_simulation:
    pelvis_deviation_m: 1.2875297393889997e-07
    swing_foot_deviation_m: 2.51313269937854e-06
    forward_sim_deviation_m: 2.51313269937854e-06
    integrator_steps: 112
  forward_sim_deviation_m: 2.51313269937854e-06
  periodicity_residual: 4.003052112011574e-09
  dynamics_residual_N: 0.05070709634145487
  pair:
    periodicity_a_to_b: 3.913607216077253e-09
    periodicity_b_to_a: 4.003052112011574e-09
    average_sagittal_velocity_mps: 0.40000000000000047
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_30_h_p0_05
step_cost:
  total: 4245.365392924309
  torque: 4137.360924952395
  posture: 108.00446797191424
problem_key: e6a5f0283f8d90cc
