problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.2
  step_height_m: 0.1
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
iterations: 9
solve_time_s: 4.719436826002493
dynamics_time_s: 1.4523047709517414
cost:
  total: 4686.823544115881
  torque: 4602.130726117473
  posture: 84.69281799840772
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.1432273628052556e-06
    stance_foot_height_m: 1.3017949847260457e-06
    rod_closure_m: 3.153360905727709e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4374081160933393e-05
    average_torso_yaw_rad: 3.596285854699853e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.5039508119720453e-11
    touchdown_foot_height_m: 2.4048818492161672e-12
    impact_velocity_xy_mps: 1.9353858793369483e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.4941828036826337e-13
  worst_violation: 1.4374081160933393e-05
  forward_simulation:
    pelvis_deviation_m: 2.0908150927233036e-05
    swing_foot_deviation_m: 0.00018814531559959992
    forward_sim_deviation_m: 0.00018814531559959992
    integrator_steps: 102
  forward_sim_deviation_m: 0.00018814531559959992
  periodicity_residual: 2.155771516854088e-08
  dynamics_residual_N: 0.22597951933066796
  pair:
    periodicity_a_to_b: 2.155771516854088e-08
    periodicity_b_to_a: 2.0128422706378046e-08
    average_sagittal_velocity_mps: -0.200000000000001
    average_lateral_velocity_mps: 0.1999999999999999
    average_sagittal_velocity_error_mps: 9.992007221626409e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_20_h_p0_10
step_cost:
  total: 4774.459816743861
  torque: 4689.283661857691
  posture: 85.17615488616988
problem_key: 5ad2c0501a8c6a83
