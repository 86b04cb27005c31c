problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.2
  step_height_m: 0.05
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
iterations: 15
solve_time_s: 10.700377778994152
dynamics_time_s: 2.9460411360050784
cost:
  total: 4516.844364566489
  torque: 4368.49979090156
  posture: 148.3445736649287
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0660101364977645e-06
    stance_foot_height_m: 2.066013393295374e-06
    rod_closure_m: 2.6198954117262474e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2737553719300644e-05
    average_torso_yaw_rad: 2.3007803820777536e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.5883733170247104e-13
    touchdown_foot_height_m: 7.573178195663388e-13
    impact_velocity_xy_mps: 6.639133687258436e-14
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.217248937900877e-15
  worst_violation: 1.2737553719300644e-05
  forward_simulation:
    pelvis_deviation_m: 2.0365372188684988e-05
    swing_foot_deviation_m: 0.00023676629198391032
    forward_sim_deviation_m: 0.00023676629198391032
    integrator_steps: 104
  forward_sim_deviation_m: 0.00023676629198391032
  periodicity_residual: 1.938454855410221e-06
  dynamics_residual_N: 0.453916616619054
  pair:
    periodicity_a_to_b: 2.8792673911759437e-08
    periodicity_b_to_a: 1.938454855410221e-06
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: -0.20000000000000018
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_20_h_p0_05
step_cost:
  total: 4459.847462348217
  torque: 4315.544778939006
  posture: 144.30268340921057
problem_key: 8d642392e6741b64
