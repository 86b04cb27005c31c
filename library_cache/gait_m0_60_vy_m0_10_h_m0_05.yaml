problem:
  speed_mps: -0.6
  lateral_speed_mps: -0.1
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
iterations: 15
solve_time_s: 4.131168332001835
dynamics_time_s: 0.9605255420610774
cost:
  total: 4031.9113290679306
  torque: 3894.759412928721
  posture: 137.15191613920945
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3358307966726546e-07
    stance_foot_height_m: 1.3358423166243139e-07
    rod_closure_m: 5.863598495636779e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.104996995887164e-07
    average_torso_yaw_rad: 4.5232551764903817e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.920153142726298e-11
    touchdown_foot_height_m: 4.611803994247765e-12
    impact_velocity_xy_mps: 1.5482445187009475e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.195044477408373e-14
  worst_violation: 4.5232551764903817e-07
  forward_simulation:
    pelvis_deviation_m: 2.8274821072373235e-07
    swing_foot_deviation_m: 3.870741266586692e-06
    forward_sim_deviation_m: 3.870741266586692e-06
    integrator_steps: 101
  forward_sim_deviation_m: 3.870741266586692e-06
  periodicity_residual: 4.3653804460142e-09
  dynamics_residual_N: 0.1683005661527588
  pair:
    periodicity_a_to_b: 4.3653804460142e-09
    periodicity_b_to_a: 4.228737027212048e-09
    average_sagittal_velocity_mps: -0.6000000000000001
    average_lateral_velocity_mps: -0.10000000000000041
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 4.0245584642661925e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_p0_10_h_m0_05
step_cost:
  total: 4043.70339164515
  torque: 3907.380401962785
  posture: 136.3229896823651
problem_key: 7c6743e45dccba65
