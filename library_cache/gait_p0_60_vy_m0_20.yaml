problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.2
  step_height_m: 0.0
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
iterations: 13
solve_time_s: 10.544180309996591
dynamics_time_s: 2.7866570810292615
cost:
  total: 3894.748770785757
  torque: 3754.2367947305356
  posture: 140.5119760552216
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.4586798166442714e-06
    stance_foot_height_m: 9.940997706264776e-07
    rod_closure_m: 1.447384434527521e-10
    friction_cone_N: 4.3156634751236835e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.776349272537712e-06
    average_torso_yaw_rad: 4.6376546568522095e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.646356875161525e-11
    touchdown_foot_height_m: 4.104022677253738e-12
    impact_velocity_xy_mps: 5.718092666029406e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.8776980798284058e-12
  worst_violation: 9.776349272537712e-06
  forward_simulation:
    pelvis_deviation_m: 9.226752728411531e-06
    swing_foot_deviation_m: 6.159036241237097e-05
    forward_sim_deviation_m: 6.159036241237097e-05
    integrator_steps: 100
  forward_sim_deviation_m: 6.159036241237097e-05
  periodicity_residual: 3.3904848484311856e-08
  dynamics_residual_N: 0.5437093827011559
  pair:
    periodicity_a_to_b: 3.3904848484311856e-08
    periodicity_b_to_a: 2.2325933324296443e-08
    average_sagittal_velocity_mps: 0.6000000000000002
    average_lateral_velocity_mps: -0.19999999999999982
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.942890293094024e-16
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_20
step_cost:
  total: 3887.3166260468647
  torque: 3743.3013487579387
  posture: 144.015277288926
problem_key: 1a560eaadd2b61bd
