problem:
  speed_mps: 0.0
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
iterations: 14
solve_time_s: 6.212565811998502
dynamics_time_s: 1.6549551930002053
cost:
  total: 4177.434835797047
  torque: 4106.947189927375
  posture: 70.48764586967211
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.323772036911148e-08
    stance_foot_height_m: 6.704712592758844e-08
    rod_closure_m: 5.6518234536895307e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.257633031894473e-08
    average_torso_yaw_rad: 2.9092240095088e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.3291531710904834e-11
    touchdown_foot_height_m: 1.1902839824884381e-12
    impact_velocity_xy_mps: 1.979785543945907e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.103828801926284e-15
  worst_violation: 2.9092240095088e-07
  forward_simulation:
    pelvis_deviation_m: 8.173914178251713e-08
    swing_foot_deviation_m: 2.4693524366805197e-06
    forward_sim_deviation_m: 2.4693524366805197e-06
    integrator_steps: 112
  forward_sim_deviation_m: 2.4693524366805197e-06
  periodicity_residual: 4.062503444757226e-09
  dynamics_residual_N: 0.037115941043552425
  pair:
    periodicity_a_to_b: 4.057124192158312e-09
    periodicity_b_to_a: 4.062503444757226e-09
    average_sagittal_velocity_mps: 1.734723475976807e-17
    average_lateral_velocity_mps: 0.09999999999999999
    average_sagittal_velocity_error_mps: 1.734723475976807e-17
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_00_vy_m0_10_h_p0_05
step_cost:
  total: 4215.136425947961
  torque: 4144.130574050583
  posture: 71.00585189737733
problem_key: a408da5552bb0461
