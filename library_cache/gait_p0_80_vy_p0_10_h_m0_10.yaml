problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.1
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
iterations: 12
solve_time_s: 3.074259715001972
dynamics_time_s: 0.7442619479770656
cost:
  total: 4607.11198319428
  torque: 4464.329764484528
  posture: 142.78221870975213
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3908267977591482e-07
    stance_foot_height_m: 1.234553687612383e-07
    rod_closure_m: 1.0504319636339687e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.002672025485965e-07
    average_torso_yaw_rad: 4.062085696499365e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.9291475124912014e-11
    touchdown_foot_height_m: 7.58008933399168e-12
    impact_velocity_xy_mps: 2.1856294551980682e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.219024881038422e-13
  worst_violation: 4.062085696499365e-07
  forward_simulation:
    pelvis_deviation_m: 3.9311520706455476e-07
    swing_foot_deviation_m: 7.034153387261092e-06
    forward_sim_deviation_m: 7.034153387261092e-06
    integrator_steps: 103
  forward_sim_deviation_m: 7.034153387261092e-06
  periodicity_residual: 4.677722653667615e-09
  dynamics_residual_N: 0.16646460945946018
  pair:
    periodicity_a_to_b: 4.676210529908076e-09
    periodicity_b_to_a: 4.677722653667615e-09
    average_sagittal_velocity_mps: 0.7999999999999999
    average_lateral_velocity_mps: 0.09999999999999948
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.273559366969494e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_80_vy_m0_10_h_m0_10
step_cost:
  total: 4577.616487281789
  torque: 4437.410501069868
  posture: 140.20598621192153
problem_key: 7f52faeee7d2fd36
