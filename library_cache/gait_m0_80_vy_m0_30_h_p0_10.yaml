problem:
  speed_mps: -0.8
  lateral_speed_mps: -0.3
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
iterations: 17
solve_time_s: 5.139197693999449
dynamics_time_s: 1.364228826991166
cost:
  total: 4824.690508527949
  torque: 4652.769031639946
  posture: 171.92147688800242
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.4044702913162954e-07
    stance_foot_height_m: 1.404470116456169e-07
    rod_closure_m: 1.499459445497564e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.129710306109582e-07
    average_torso_yaw_rad: 4.320576212839093e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.031571576349262e-14
    touchdown_foot_height_m: 8.395506512215434e-13
    impact_velocity_xy_mps: 4.389870411625196e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.5757174171303632e-14
  worst_violation: 4.320576212839093e-07
  forward_simulation:
    pelvis_deviation_m: 5.117054225039042e-07
    swing_foot_deviation_m: 7.030365805244562e-06
    forward_sim_deviation_m: 7.030365805244562e-06
    integrator_steps: 102
  forward_sim_deviation_m: 7.030365805244562e-06
  periodicity_residual: 3.815306293120102e-09
  dynamics_residual_N: 0.19625438031254028
  pair:
    periodicity_a_to_b: 3.815306293120102e-09
    periodicity_b_to_a: 3.5744732729270368e-09
    average_sagittal_velocity_mps: -0.8000000000000003
    average_lateral_velocity_mps: -0.2999999999999999
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_p0_30_h_p0_10
step_cost:
  total: 4737.156161223711
  torque: 4573.150412013259
  posture: 164.0057492104529
problem_key: d6d6f8e358745303
