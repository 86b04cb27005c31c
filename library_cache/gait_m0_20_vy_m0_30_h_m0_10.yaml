problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.3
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
iterations: 10
solve_time_s: 5.426771689002635
dynamics_time_s: 1.1331352669658372
cost:
  total: 4533.099704613287
  torque: 4418.082444932708
  posture: 115.0172596805782
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0856466370334772e-07
    stance_foot_height_m: 1.0172769954880367e-07
    rod_closure_m: 6.211575698245042e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.387571473766294e-08
    average_torso_yaw_rad: 3.3440349459835667e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.242166604694845e-10
    touchdown_foot_height_m: 5.680152181941622e-11
    impact_velocity_xy_mps: 2.273448096445918e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.5424107263916085e-13
  worst_violation: 3.3440349459835667e-07
  forward_simulation:
    pelvis_deviation_m: 1.732374787371817e-07
    swing_foot_deviation_m: 1.193171577678447e-06
    forward_sim_deviation_m: 1.193171577678447e-06
    integrator_steps: 109
  forward_sim_deviation_m: 1.193171577678447e-06
  periodicity_residual: 4.161235550581566e-09
  dynamics_residual_N: 0.04310132917288456
  pair:
    periodicity_a_to_b: 4.161235550581566e-09
    periodicity_b_to_a: 3.877697496434962e-09
    average_sagittal_velocity_mps: -0.2000000000000001
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_p0_30_h_m0_10
step_cost:
  total: 4686.790192436778
  torque: 4568.3415018164615
  posture: 118.4486906203164
problem_key: ba6cbce5d8952404
