problem:
  speed_mps: -0.4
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
iterations: 17
solve_time_s: 11.048188699998718
dynamics_time_s: 2.6087872410207638
cost:
  total: 3978.9172820935637
  torque: 3867.206644762344
  posture: 111.7106373312198
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.289183020614093e-07
    stance_foot_height_m: 8.280859991466327e-08
    rod_closure_m: 4.530253949752705e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5497733275176425e-07
    average_torso_yaw_rad: 2.9373351930503475e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.288396701169366e-11
    touchdown_foot_height_m: 4.499116357248312e-12
    impact_velocity_xy_mps: 4.661811214834444e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.892264536872972e-13
  worst_violation: 2.9373351930503475e-07
  forward_simulation:
    pelvis_deviation_m: 1.0093660524344274e-07
    swing_foot_deviation_m: 5.823266903029605e-07
    forward_sim_deviation_m: 5.823266903029605e-07
    integrator_steps: 104
  forward_sim_deviation_m: 5.823266903029605e-07
  periodicity_residual: 4.25027336936612e-09
  dynamics_residual_N: 0.06600501187248042
  pair:
    periodicity_a_to_b: 4.25027336936612e-09
    periodicity_b_to_a: 4.133102610159867e-09
    average_sagittal_velocity_mps: -0.40000000000000174
    average_lateral_velocity_mps: -0.09999999999999978
    average_sagittal_velocity_error_mps: 1.7208456881689926e-15
    average_lateral_velocity_error_mps: 2.220446049250313e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_p0_10_h_m0_05
step_cost:
  total: 3992.6150210281426
  torque: 3882.3902686012134
  posture: 110.22475242692904
problem_key: ec31552f5b32d94d
