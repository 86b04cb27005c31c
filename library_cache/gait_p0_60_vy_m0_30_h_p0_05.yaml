problem:
  speed_mps: 0.6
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
iterations: 18
solve_time_s: 5.822485058000893
dynamics_time_s: 1.3588797730626538
cost:
  total: 4383.908077224292
  torque: 4214.269254834683
  posture: 169.63882238960895
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.192278727782055e-08
    stance_foot_height_m: 9.192345153119508e-08
    rod_closure_m: 7.186284900484452e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1339264826352351e-07
    average_torso_yaw_rad: 3.6669093121427694e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.665914888113405e-13
    touchdown_foot_height_m: 5.669145708431245e-13
    impact_velocity_xy_mps: 1.6610490760626817e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.4921397450962104e-13
  worst_violation: 3.6669093121427694e-07
  forward_simulation:
    pelvis_deviation_m: 2.6723139413667667e-07
    swing_foot_deviation_m: 4.020204561647475e-06
    forward_sim_deviation_m: 4.020204561647475e-06
    integrator_steps: 110
  forward_sim_deviation_m: 4.020204561647475e-06
  periodicity_residual: 4.039477641271105e-09
  dynamics_residual_N: 0.07667966147802119
  pair:
    periodicity_a_to_b: 3.880362697827877e-09
    periodicity_b_to_a: 4.039477641271105e-09
    average_sagittal_velocity_mps: 0.5999999999999989
    average_lateral_velocity_mps: -0.30000000000000027
    average_sagittal_velocity_error_mps: 1.1102230246251565e-15
    average_lateral_velocity_error_mps: 2.7755575615628914e-16
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_30_h_p0_05
step_cost:
  total: 4335.744764601079
  torque: 4162.738819961012
  posture: 173.005944640066
problem_key: 992c76febe7d4ad4
