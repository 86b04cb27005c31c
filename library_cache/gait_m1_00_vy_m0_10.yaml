problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.1
  step_height_m: 0.0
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
iterations: 13
solve_time_s: 9.061275298998225
dynamics_time_s: 2.5021766479767393
cost:
  total: 4046.272667713135
  torque: 3910.87236046835
  posture: 135.40030724478453
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.248883191988127e-06
    stance_foot_height_m: 1.3067622947962598e-06
    rod_closure_m: 1.7513734906771106e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.662467273992403e-06
    average_torso_yaw_rad: 2.62849503059482e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.7433525784202706e-13
    touchdown_foot_height_m: 6.249792350310202e-13
    impact_velocity_xy_mps: 2.731148640577885e-14
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.6629367034256575e-15
  worst_violation: 9.662467273992403e-06
  forward_simulation:
    pelvis_deviation_m: 1.4471414348016104e-05
    swing_foot_deviation_m: 0.00018822082115326868
    forward_sim_deviation_m: 0.00018822082115326868
    integrator_steps: 104
  forward_sim_deviation_m: 0.00018822082115326868
  periodicity_residual: 5.245130598741099e-07
  dynamics_residual_N: 0.42784368863328837
  pair:
    periodicity_a_to_b: 3.534732329057988e-08
    periodicity_b_to_a: 5.245130598741099e-07
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: -0.09999999999999995
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual from one step
partner: gait_m1_00_vy_p0_10
step_cost:
  total: 4030.3244482476607
  torque: 3896.486632477287
  posture: 133.83781577037357
problem_key: 709a304ba747a4aa
