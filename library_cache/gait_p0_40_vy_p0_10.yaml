problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.1
  step_height_m: 0.0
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
iterations: 18
solve_time_s: 4.108006830996601
dynamics_time_s: 0.9544050180338672
cost:
  total: 3758.7536988338243
  torque: 3654.4693947594133
  posture: 104.28430407441044
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0529734262298973e-07
    stance_foot_height_m: 5.407225343173616e-08
    rod_closure_m: 3.521216651591885e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5795238103413216e-07
    average_torso_yaw_rad: 2.981617835853649e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0702004646167341e-14
    touchdown_foot_height_m: 1.8486601138789638e-13
    impact_velocity_xy_mps: 9.188756743341853e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.9753977059954195e-14
  worst_violation: 2.981617835853649e-07
  forward_simulation:
    pelvis_deviation_m: 1.357167200463071e-07
    swing_foot_deviation_m: 2.711468203798318e-06
    forward_sim_deviation_m: 2.711468203798318e-06
    integrator_steps: 104
  forward_sim_deviation_m: 2.711468203798318e-06
  periodicity_residual: 4.282913579345404e-09
  dynamics_residual_N: 0.07255287348430883
  pair:
    periodicity_a_to_b: 4.251331509053102e-09
    periodicity_b_to_a: 4.282913579345404e-09
    average_sagittal_velocity_mps: 0.4000000000000001
    average_lateral_velocity_mps: 0.10000000000000002
    average_sagittal_velocity_error_mps: 5.551115123125783e-17
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_m0_10
step_cost:
  total: 3755.54502482657
  torque: 3653.7826258762857
  posture: 101.76239895028428
problem_key: 8e3e4775957b7643
