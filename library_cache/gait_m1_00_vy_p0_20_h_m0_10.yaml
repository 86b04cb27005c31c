problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.2
  step_height_m: -0.1
  step_time_s: 0.4
  num_knots: 18
  refined_end_intervals: 2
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
    cold_start: touchdown_first
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 22
solve_time_s: 18.988644570999895
dynamics_time_s: 6.156468418921577
cost:
  total: 4571.378177588922
  torque: 4407.889670998546
  posture: 163.48850659037632
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.224692316047828e-06
    stance_foot_height_m: 3.008798580443617e-06
    rod_closure_m: 1.5176615519862935e-10
    friction_cone_N: 3.3074594338191145e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3738846963539163e-05
    average_torso_yaw_rad: 2.1778683151709756e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0259029179504574e-10
    touchdown_foot_height_m: 9.771045084150387e-12
    impact_velocity_xy_mps: 2.015523165033173e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0480505352461478e-13
  worst_violation: 1.3738846963539163e-05
  forward_simulation:
    pelvis_deviation_m: 1.5402130750110716e-05
    swing_foot_deviation_m: 0.0001806292889915577
    forward_sim_deviation_m: 0.0001806292889915577
    integrator_steps: 98
  forward_sim_deviation_m: 0.0001806292889915577
  periodicity_residual: 1.963883249134213e-06
  dynamics_residual_N: 0.3241466054879538
  pair:
    periodicity_a_to_b: 1.963883249134213e-06
    periodicity_b_to_a: 2.6999771751690105e-08
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: 0.1999999999999999
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_m0_20_h_m0_10
step_cost:
  total: 4543.91057987214
  torque: 4380.32259546298
  posture: 163.5879844091601
problem_key: c2ddb5be8ff29b69
