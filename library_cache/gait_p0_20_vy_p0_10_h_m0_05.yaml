problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.1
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
iterations: 13
solve_time_s: 3.712318227997457
dynamics_time_s: 0.9108698680138332
cost:
  total: 4059.109893105371
  torque: 3982.6824095439815
  posture: 76.42748356138975
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0011777057394866e-07
    stance_foot_height_m: 6.685583969767706e-08
    rod_closure_m: 4.189626423567461e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.558106791904342e-08
    average_torso_yaw_rad: 2.1301979091911324e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.8397541674839442e-11
    touchdown_foot_height_m: 2.644100216553369e-12
    impact_velocity_xy_mps: 1.7384942877646248e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.52811138479592e-14
  worst_violation: 2.1301979091911324e-07
  forward_simulation:
    pelvis_deviation_m: 1.0922037593503986e-07
    swing_foot_deviation_m: 1.8134298478394287e-06
    forward_sim_deviation_m: 1.8134298478394287e-06
    integrator_steps: 112
  forward_sim_deviation_m: 1.8134298478394287e-06
  periodicity_residual: 4.357799343601698e-09
  dynamics_residual_N: 0.04103992442045268
  pair:
    periodicity_a_to_b: 4.3100151225772265e-09
    periodicity_b_to_a: 4.357799343601698e-09
    average_sagittal_velocity_mps: 0.2000000000000004
    average_lateral_velocity_mps: 0.09999999999999985
    average_sagittal_velocity_error_mps: 3.885780586188048e-16
    average_lateral_velocity_error_mps: 1.5265566588595902e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_20_vy_m0_10_h_m0_05
step_cost:
  total: 4024.8847970310717
  torque: 3949.064713715822
  posture: 75.82008331524966
problem_key: cdddc7f75f3460ff
