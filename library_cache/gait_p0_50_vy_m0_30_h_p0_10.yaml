problem:
  speed_mps: 0.5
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
solve_time_s: 5.891420701002062
dynamics_time_s: 1.3704362359712832
cost:
  total: 4769.631348773324
  torque: 4608.365010615467
  posture: 161.26633815785658
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.749052538171599e-08
    stance_foot_height_m: 9.748616026927781e-08
    rod_closure_m: 1.0349132661957583e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0247755671896554e-07
    average_torso_yaw_rad: 3.0117116320532277e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.153709696288793e-11
    touchdown_foot_height_m: 1.071530364438189e-11
    impact_velocity_xy_mps: 2.480404076576903e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2256862191861728e-13
  worst_violation: 3.0117116320532277e-07
  forward_simulation:
    pelvis_deviation_m: 2.815097056551019e-07
    swing_foot_deviation_m: 4.507578021630315e-06
    forward_sim_deviation_m: 4.507578021630315e-06
    integrator_steps: 111
  forward_sim_deviation_m: 4.507578021630315e-06
  periodicity_residual: 4.009801379822875e-09
  dynamics_residual_N: 0.09308903192112439
  pair:
    periodicity_a_to_b: 3.4632092749120602e-09
    periodicity_b_to_a: 4.009801379822875e-09
    average_sagittal_velocity_mps: 0.4999999999999855
    average_lateral_velocity_mps: -0.3000000000000033
    average_sagittal_velocity_error_mps: 1.4488410471358293e-14
    average_lateral_velocity_error_mps: 3.3306690738754696e-15
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_p0_30_h_p0_10
step_cost:
  total: 4701.081664614855
  torque: 4536.97109508073
  posture: 164.11056953412455
problem_key: 948735be884670d5
