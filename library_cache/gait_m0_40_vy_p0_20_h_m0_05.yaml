problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.2
  step_height_m: -0.05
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
iterations: 16
solve_time_s: 9.278471719000663
dynamics_time_s: 2.1507682610172196
cost:
  total: 4040.7732152610943
  torque: 3942.4080854982963
  posture: 98.36512976279815
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.533151332230538e-08
    stance_foot_height_m: 8.539161221871039e-08
    rod_closure_m: 4.7483350584798245e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.362009197838813e-08
    average_torso_yaw_rad: 2.941631082085472e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.628735478724623e-13
    touchdown_foot_height_m: 4.2001124800350453e-14
    impact_velocity_xy_mps: 8.811067760822189e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1102230246251565e-16
  worst_violation: 2.941631082085472e-07
  forward_simulation:
    pelvis_deviation_m: 1.2190229260627008e-07
    swing_foot_deviation_m: 1.6005564382261912e-06
    forward_sim_deviation_m: 1.6005564382261912e-06
    integrator_steps: 108
  forward_sim_deviation_m: 1.6005564382261912e-06
  periodicity_residual: 4.022299777972638e-09
  dynamics_residual_N: 0.04964852438240985
  pair:
    periodicity_a_to_b: 3.806141207762792e-09
    periodicity_b_to_a: 4.022299777972638e-09
    average_sagittal_velocity_mps: -0.4000000000000001
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 5.551115123125783e-17
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_m0_20_h_m0_05
step_cost:
  total: 3989.154534697217
  torque: 3891.3669182317863
  posture: 97.78761646543101
problem_key: 5a1b8cead2a38f48
