problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.1
  step_height_m: 0.1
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
solve_time_s: 3.5894044950036914
dynamics_time_s: 0.8883260440197773
cost:
  total: 4610.6277460134515
  torque: 4529.572760568388
  posture: 81.05498544506314
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.56468090199014e-08
    stance_foot_height_m: 7.77850414496184e-08
    rod_closure_m: 1.011971617614904e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.447767050494256e-08
    average_torso_yaw_rad: 3.52844395135098e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.771302006106783e-12
    touchdown_foot_height_m: 9.583722704320508e-13
    impact_velocity_xy_mps: 1.6815361711559895e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.773959005888173e-14
  worst_violation: 3.52844395135098e-07
  forward_simulation:
    pelvis_deviation_m: 1.4610445642869736e-07
    swing_foot_deviation_m: 3.184681003219555e-06
    forward_sim_deviation_m: 3.184681003219555e-06
    integrator_steps: 112
  forward_sim_deviation_m: 3.184681003219555e-06
  periodicity_residual: 3.948280147270111e-09
  dynamics_residual_N: 0.07531335524447513
  pair:
    periodicity_a_to_b: 3.815883831137512e-09
    periodicity_b_to_a: 3.948280147270111e-09
    average_sagittal_velocity_mps: 0.20000000000000012
    average_lateral_velocity_mps: -0.09999999999999998
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_20_vy_p0_10_h_p0_10
step_cost:
  total: 4576.266537985832
  torque: 4495.844747999332
  posture: 80.42178998649985
problem_key: 85f35237dc7456f6
