problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.3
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
iterations: 15
solve_time_s: 11.57807813600084
dynamics_time_s: 3.3865534999931697
cost:
  total: 4091.308010692357
  torque: 3923.050019623382
  posture: 168.25799106897537
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.9013277224182454e-06
    stance_foot_height_m: 8.420157758190494e-07
    rod_closure_m: 1.436787355757474e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.062942065013803e-06
    average_torso_yaw_rad: 5.527976963399898e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2133288360481528e-11
    touchdown_foot_height_m: 1.2476894517554626e-12
    impact_velocity_xy_mps: 1.9894363934014336e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.195044477408373e-14
  worst_violation: 9.062942065013803e-06
  forward_simulation:
    pelvis_deviation_m: 7.179287144522528e-06
    swing_foot_deviation_m: 3.128937372313942e-05
    forward_sim_deviation_m: 3.128937372313942e-05
    integrator_steps: 101
  forward_sim_deviation_m: 3.128937372313942e-05
  periodicity_residual: 4.46324941449916e-08
  dynamics_residual_N: 0.54372299780578
  pair:
    periodicity_a_to_b: 2.1415483164588522e-08
    periodicity_b_to_a: 4.46324941449916e-08
    average_sagittal_velocity_mps: 0.8000000000000005
    average_lateral_velocity_mps: 0.2999999999999997
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-16
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_m0_30
step_cost:
  total: 4126.310192793855
  torque: 3962.087586575025
  posture: 164.2226062188304
problem_key: 6517c9777974f050
