problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.3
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
iterations: 15
solve_time_s: 4.221876422001515
dynamics_time_s: 0.9909729839855572
cost:
  total: 4612.376168296441
  torque: 4423.277708784593
  posture: 189.09845951184823
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.81541445751221e-07
    stance_foot_height_m: 1.4636784262389568e-07
    rod_closure_m: 1.045905584362572e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.533134072690755e-07
    average_torso_yaw_rad: 1.9953999187021822e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2720904005923503e-10
    touchdown_foot_height_m: 1.259231607875222e-11
    impact_velocity_xy_mps: 1.159176921117222e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1102230246251565e-15
  worst_violation: 1.9953999187021822e-07
  forward_simulation:
    pelvis_deviation_m: 3.895951858153433e-07
    swing_foot_deviation_m: 2.386429932559284e-06
    forward_sim_deviation_m: 2.386429932559284e-06
    integrator_steps: 101
  forward_sim_deviation_m: 2.386429932559284e-06
  periodicity_residual: 4.051080360056858e-09
  dynamics_residual_N: 0.08410535846053335
  pair:
    periodicity_a_to_b: 3.5930840525111307e-09
    periodicity_b_to_a: 4.051080360056858e-09
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_m0_30_h_m0_10
step_cost:
  total: 4570.124318032366
  torque: 4380.389612950158
  posture: 189.73470508220848
problem_key: 39c3530eae06ef2a
