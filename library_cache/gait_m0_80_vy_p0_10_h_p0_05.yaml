problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.1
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
iterations: 13
solve_time_s: 6.624019943999883
dynamics_time_s: 1.5333561960142106
cost:
  total: 4322.441424510933
  torque: 4187.029932687608
  posture: 135.4114918233249
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6198382156440427e-07
    stance_foot_height_m: 1.242287157379729e-07
    rod_closure_m: 7.42474970394369e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.419640307630402e-07
    average_torso_yaw_rad: 4.775823146685194e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.3096336159653655e-11
    touchdown_foot_height_m: 3.794048408778394e-12
    impact_velocity_xy_mps: 2.644335618529059e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.306066779870889e-14
  worst_violation: 4.775823146685194e-07
  forward_simulation:
    pelvis_deviation_m: 2.2411807606168388e-07
    swing_foot_deviation_m: 3.549071873644299e-06
    forward_sim_deviation_m: 3.549071873644299e-06
    integrator_steps: 104
  forward_sim_deviation_m: 3.549071873644299e-06
  periodicity_residual: 4.1396656103032115e-09
  dynamics_residual_N: 0.05312919123409188
  pair:
    periodicity_a_to_b: 4.031956102323875e-09
    periodicity_b_to_a: 4.1396656103032115e-09
    average_sagittal_velocity_mps: -0.8000000000000003
    average_lateral_velocity_mps: 0.1000000000000001
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 9.71445146547012e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_80_vy_m0_10_h_p0_05
step_cost:
  total: 4350.429310834742
  torque: 4212.861304947189
  posture: 137.56800588755362
problem_key: 3f8b2bc1792204a2
