problem:
  speed_mps: -0.8
  lateral_speed_mps: -0.2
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
iterations: 15
solve_time_s: 11.09773982600018
dynamics_time_s: 2.602015739044873
cost:
  total: 3907.1966811134125
  torque: 3759.163181511997
  posture: 148.03349960141512
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0776831582681723e-07
    stance_foot_height_m: 1.0718956523769751e-07
    rod_closure_m: 6.118494599860469e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1892614215894186e-07
    average_torso_yaw_rad: 4.5475121397253043e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.813234767805893e-12
    touchdown_foot_height_m: 9.498443698241488e-13
    impact_velocity_xy_mps: 9.49676101646979e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.6629367034256575e-15
  worst_violation: 4.5475121397253043e-07
  forward_simulation:
    pelvis_deviation_m: 1.8789594827766232e-07
    swing_foot_deviation_m: 5.68471494654127e-06
    forward_sim_deviation_m: 5.68471494654127e-06
    integrator_steps: 100
  forward_sim_deviation_m: 5.68471494654127e-06
  periodicity_residual: 4.2832158375638585e-09
  dynamics_residual_N: 0.22172705590999264
  pair:
    periodicity_a_to_b: 4.2832158375638585e-09
    periodicity_b_to_a: 4.015431764869959e-09
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: -0.19999999999999998
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_p0_20
step_cost:
  total: 3856.9009681998373
  torque: 3712.1472290562647
  posture: 144.7537391435724
problem_key: 5e3be8b7fbeeb867
