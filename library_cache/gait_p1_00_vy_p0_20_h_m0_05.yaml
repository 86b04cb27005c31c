problem:
  speed_mps: 1.0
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
iterations: 12
solve_time_s: 3.2714525039991713
dynamics_time_s: 0.6701988799832179
cost:
  total: 4496.836020353489
  torque: 4339.93363302356
  posture: 156.9023873299298
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6278137589254005e-07
    stance_foot_height_m: 1.3430755272519912e-07
    rod_closure_m: 9.242262510866794e-11
    friction_cone_N: 2.7664802545840975e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.075361196381824e-07
    average_torso_yaw_rad: 4.700353556949619e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.3132752154983446e-11
    touchdown_foot_height_m: 1.5013545962005992e-12
    impact_velocity_xy_mps: 1.3688977035242189e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.5091040356528538e-14
  worst_violation: 4.700353556949619e-07
  forward_simulation:
    pelvis_deviation_m: 2.3619288897921082e-07
    swing_foot_deviation_m: 3.5980709916732034e-06
    forward_sim_deviation_m: 3.5980709916732034e-06
    integrator_steps: 105
  forward_sim_deviation_m: 3.5980709916732034e-06
  periodicity_residual: 4.510282369807328e-09
  dynamics_residual_N: 0.12990613070586932
  pair:
    periodicity_a_to_b: 4.510282369807328e-09
    periodicity_b_to_a: 4.471739867284441e-09
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_20_h_m0_05
step_cost:
  total: 4437.137619482619
  torque: 4284.964382613733
  posture: 152.17323686888625
problem_key: 1a96c6ef312e7eb2
