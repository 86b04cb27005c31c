problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.1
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
iterations: 16
solve_time_s: 13.483086283005832
dynamics_time_s: 3.838473560012062
cost:
  total: 4205.761825664941
  torque: 4093.869659838399
  posture: 111.89216582654196
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.5718079310482755e-06
    stance_foot_height_m: 9.435231455301452e-07
    rod_closure_m: 1.799611570874049e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1125418451559627e-05
    average_torso_yaw_rad: 3.675188847110551e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.083587916525416e-11
    touchdown_foot_height_m: 1.0043077480759166e-12
    impact_velocity_xy_mps: 1.678490679779543e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.55351295663786e-14
  worst_violation: 1.1125418451559627e-05
  forward_simulation:
    pelvis_deviation_m: 1.1776916666009468e-05
    swing_foot_deviation_m: 6.414984773727405e-05
    forward_sim_deviation_m: 6.414984773727405e-05
    integrator_steps: 100
  forward_sim_deviation_m: 6.414984773727405e-05
  periodicity_residual: 2.0341291984138365e-08
  dynamics_residual_N: 0.4553827731005491
  pair:
    periodicity_a_to_b: 2.0341291984138365e-08
    periodicity_b_to_a: 1.842174968125221e-08
    average_sagittal_velocity_mps: 0.40000000000000047
    average_lateral_velocity_mps: -0.10000000000000012
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_p0_10_h_p0_05
step_cost:
  total: 4193.793863489171
  torque: 4079.398101746433
  posture: 114.39576174273756
problem_key: c1296dbe2ddebcca
