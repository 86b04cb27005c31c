problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.1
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
iterations: 16
solve_time_s: 12.394695429000421
dynamics_time_s: 3.540874852980778
cost:
  total: 4205.7618256650785
  torque: 4093.869659859407
  posture: 111.8921658056711
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.064436895002353e-06
    stance_foot_height_m: 8.347847327630498e-07
    rod_closure_m: 1.8139401092298613e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0682952705676792e-05
    average_torso_yaw_rad: 3.6617561080098254e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.309829000876137e-12
    touchdown_foot_height_m: 1.073238720117331e-12
    impact_velocity_xy_mps: 4.322653346378047e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.6193270602780103e-14
  worst_violation: 1.0682952705676792e-05
  forward_simulation:
    pelvis_deviation_m: 7.781749386758386e-06
    swing_foot_deviation_m: 4.004527618605587e-05
    forward_sim_deviation_m: 4.004527618605587e-05
    integrator_steps: 100
  forward_sim_deviation_m: 4.004527618605587e-05
  periodicity_residual: 2.0341292872316785e-08
  dynamics_residual_N: 0.2862520653064955
  pair:
    periodicity_a_to_b: 1.8421750347386023e-08
    periodicity_b_to_a: 2.0341292872316785e-08
    average_sagittal_velocity_mps: 0.40000000000000047
    average_lateral_velocity_mps: 0.10000000000000012
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_m0_10_h_p0_05
step_cost:
  total: 4217.729787976834
  torque: 4108.341218080051
  posture: 109.38856989678364
problem_key: 9a880e581b140c2c
