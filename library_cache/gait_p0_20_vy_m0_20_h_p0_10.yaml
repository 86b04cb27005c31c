problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.2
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
iterations: 7
solve_time_s: 3.662347151002905
dynamics_time_s: 0.9197043099920847
cost:
  total: 4718.190540651358
  torque: 4632.05170041217
  posture: 86.13884023918699
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 5.573630919464279e-06
    stance_foot_height_m: 1.6548048754547184e-06
    rod_closure_m: 2.532913878638965e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1449656723034042e-05
    average_torso_yaw_rad: 3.8436040500420925e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0980654611006587e-11
    touchdown_foot_height_m: 1.14810938534049e-12
    impact_velocity_xy_mps: 5.443168693552991e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.0317085487658915e-12
  worst_violation: 1.1449656723034042e-05
  forward_simulation:
    pelvis_deviation_m: 1.9712113982495514e-05
    swing_foot_deviation_m: 0.00013560402033603206
    forward_sim_deviation_m: 0.00013560402033603206
    integrator_steps: 101
  forward_sim_deviation_m: 0.00013560402033603206
  periodicity_residual: 1.6753670450952995e-08
  dynamics_residual_N: 0.3790013663211198
  pair:
    periodicity_a_to_b: 1.6753670450952995e-08
    periodicity_b_to_a: 1.529447857251398e-08
    average_sagittal_velocity_mps: 0.20000000000000315
    average_lateral_velocity_mps: -0.1999999999999998
    average_sagittal_velocity_error_mps: 3.1363800445660672e-15
    average_lateral_velocity_error_mps: 2.220446049250313e-16
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_20_h_p0_10
step_cost:
  total: 4628.9116726886305
  torque: 4543.744840633271
  posture: 85.16683205535874
problem_key: 4a9531de314a274f
