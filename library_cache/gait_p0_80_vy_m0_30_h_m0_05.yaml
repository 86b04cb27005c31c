problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.3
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
solve_time_s: 3.6350183069953346
dynamics_time_s: 0.9061615970204002
cost:
  total: 4379.660860550264
  torque: 4203.216186196642
  posture: 176.44467435362247
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.725986305406435e-07
    stance_foot_height_m: 9.06732576036462e-08
    rod_closure_m: 5.08010300492856e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0494809706596437e-07
    average_torso_yaw_rad: 4.1765191911564796e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.432882162105117e-14
    touchdown_foot_height_m: 6.690967224720623e-13
    impact_velocity_xy_mps: 7.191064584077811e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2212453270876722e-14
  worst_violation: 4.1765191911564796e-07
  forward_simulation:
    pelvis_deviation_m: 3.243934753607577e-07
    swing_foot_deviation_m: 3.174101843479458e-06
    forward_sim_deviation_m: 3.174101843479458e-06
    integrator_steps: 108
  forward_sim_deviation_m: 3.174101843479458e-06
  periodicity_residual: 4.359279826005036e-09
  dynamics_residual_N: 0.13097770537093467
  pair:
    periodicity_a_to_b: 4.359279826005036e-09
    periodicity_b_to_a: 4.351897509025093e-09
    average_sagittal_velocity_mps: 0.8000000000000003
    average_lateral_velocity_mps: -0.29999999999999993
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_p0_30_h_m0_05
step_cost:
  total: 4464.795981455482
  torque: 4281.52432830864
  posture: 183.27165314684262
problem_key: 8ee88f7dfdf27abc
