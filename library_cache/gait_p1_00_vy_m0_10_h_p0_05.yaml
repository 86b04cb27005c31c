problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.1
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
iterations: 12
solve_time_s: 4.150860465997539
dynamics_time_s: 0.9670796549835359
cost:
  total: 4618.800829121388
  torque: 4470.786490826009
  posture: 148.01433829537967
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6347200124111616e-07
    stance_foot_height_m: 1.6347069508454437e-07
    rod_closure_m: 1.0826728402690833e-10
    friction_cone_N: 2.501346763414187e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.643811521681221e-07
    average_torso_yaw_rad: 5.755370805101117e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.763250084091347e-12
    touchdown_foot_height_m: 8.658143646478322e-13
    impact_velocity_xy_mps: 9.629430499508151e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.7755575615628914e-14
  worst_violation: 5.755370805101117e-07
  forward_simulation:
    pelvis_deviation_m: 5.04981789101267e-07
    swing_foot_deviation_m: 6.246080007757463e-06
    forward_sim_deviation_m: 6.246080007757463e-06
    integrator_steps: 102
  forward_sim_deviation_m: 6.246080007757463e-06
  periodicity_residual: 4.05409528170253e-09
  dynamics_residual_N: 0.11245873438276632
  pair:
    periodicity_a_to_b: 3.949828908389463e-09
    periodicity_b_to_a: 4.05409528170253e-09
    average_sagittal_velocity_mps: 1.0
    average_lateral_velocity_mps: -0.10000000000000005
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 4.163336342344337e-17
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_p0_10_h_p0_05
step_cost:
  total: 4607.5309409209685
  torque: 4458.224199823344
  posture: 149.30674109762495
problem_key: 97bf9e12c578df4a
