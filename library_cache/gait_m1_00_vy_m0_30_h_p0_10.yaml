problem:
  speed_mps: -1.0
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
iterations: 13
solve_time_s: 7.469484453002224
dynamics_time_s: 1.8981626760214567
cost:
  total: 4972.757373418635
  torque: 4799.489101388632
  posture: 173.26827203000272
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.4991438089528852e-07
    stance_foot_height_m: 1.4990857900160082e-07
    rod_closure_m: 2.1866231048051077e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1147993200022238e-07
    average_torso_yaw_rad: 1.440240680796595e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.1833349313334534e-11
    touchdown_foot_height_m: 6.054157175583441e-12
    impact_velocity_xy_mps: 1.1383286674382376e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.038813976123492e-14
  worst_violation: 2.1147993200022238e-07
  forward_simulation:
    pelvis_deviation_m: 4.040128509018577e-07
    swing_foot_deviation_m: 8.134437936204457e-06
    forward_sim_deviation_m: 8.134437936204457e-06
    integrator_steps: 106
  forward_sim_deviation_m: 8.134437936204457e-06
  periodicity_residual: 4.180551016474965e-09
  dynamics_residual_N: 0.2703141988855329
  pair:
    periodicity_a_to_b: 4.180551016474965e-09
    periodicity_b_to_a: 3.878593002326625e-09
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: -0.2999999999999999
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_30_h_p0_10
step_cost:
  total: 4879.314518115395
  torque: 4714.822321793483
  posture: 164.49219632191185
problem_key: 9717a6e6f5346c79
