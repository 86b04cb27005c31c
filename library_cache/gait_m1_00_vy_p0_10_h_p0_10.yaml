problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.1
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
iterations: 45
solve_time_s: 34.978931446996285
dynamics_time_s: 10.830172914087598
cost:
  total: 4912.144481380637
  torque: 4777.7052346135115
  posture: 134.4392467671256
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.9449504162781803e-06
    stance_foot_height_m: 2.7737199624899844e-06
    rod_closure_m: 4.397383568388591e-10
    friction_cone_N: 2.3017313130817513e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.6249799228741663e-05
    average_torso_yaw_rad: 2.335299864489153e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2408564607870971e-10
    touchdown_foot_height_m: 1.2095241475051921e-11
    impact_velocity_xy_mps: 1.5225459781831319e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2168044349891716e-13
  worst_violation: 1.6249799228741663e-05
  forward_simulation:
    pelvis_deviation_m: 2.927573874695479e-05
    swing_foot_deviation_m: 0.0003659071598843527
    forward_sim_deviation_m: 0.0003659071598843527
    integrator_steps: 104
  forward_sim_deviation_m: 0.0003659071598843527
  periodicity_residual: 1.927881397412179e-06
  dynamics_residual_N: 0.3708365600109733
  pair:
    periodicity_a_to_b: 1.927881397412179e-06
    periodicity_b_to_a: 4.3138259742114826e-08
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: 0.09999999999999984
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual from one step
partner: gait_m1_00_vy_m0_10_h_p0_10
step_cost:
  total: 4943.065005402697
  torque: 4806.274654734025
  posture: 136.79035066867274
problem_key: fcf135db01f31a1b
