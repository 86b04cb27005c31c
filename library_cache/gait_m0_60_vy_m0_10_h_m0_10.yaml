problem:
  speed_mps: -0.6
  lateral_speed_mps: -0.1
  step_height_m: -0.1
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
iterations: 12
solve_time_s: 7.54916403000243
dynamics_time_s: 2.0280253819801146
cost:
  total: 4310.960372779042
  torque: 4167.862358303244
  posture: 143.09801447579736
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.4123812589482707e-06
    stance_foot_height_m: 1.990931640979965e-06
    rod_closure_m: 1.3325407444142456e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.363968116737399e-06
    average_torso_yaw_rad: 4.2246623032987304e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.825990089024453e-12
    touchdown_foot_height_m: 1.3136158827364852e-12
    impact_velocity_xy_mps: 1.0196482547186747e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.4854784069484595e-13
  worst_violation: 8.363968116737399e-06
  forward_simulation:
    pelvis_deviation_m: 1.0290472908327264e-05
    swing_foot_deviation_m: 0.00010193763124322487
    forward_sim_deviation_m: 0.00010193763124322487
    integrator_steps: 99
  forward_sim_deviation_m: 0.00010193763124322487
  periodicity_residual: 3.5782371732295815e-08
  dynamics_residual_N: 0.24643287554947513
  pair:
    periodicity_a_to_b: 2.3743940480436265e-08
    periodicity_b_to_a: 3.5782371732295815e-08
    average_sagittal_velocity_mps: -0.6000000000000005
    average_lateral_velocity_mps: -0.09999999999999981
    average_sagittal_velocity_error_mps: 5.551115123125783e-16
    average_lateral_velocity_error_mps: 1.942890293094024e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_p0_10_h_m0_10
step_cost:
  total: 4322.783496855682
  torque: 4180.23505903967
  posture: 142.5484378160118
problem_key: c23daf9ef25c0d07
