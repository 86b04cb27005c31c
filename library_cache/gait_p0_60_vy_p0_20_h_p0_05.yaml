problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.2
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
iterations: 12
solve_time_s: 3.221067578997463
dynamics_time_s: 0.9298967190043186
cost:
  total: 4339.5504492167765
  torque: 4192.945528883785
  posture: 146.60492033299187
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.7918353844996746e-06
    stance_foot_height_m: 9.621806541307287e-07
    rod_closure_m: 2.044140412493789e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0872582575684956e-05
    average_torso_yaw_rad: 4.728430676344264e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.696334484658727e-12
    touchdown_foot_height_m: 9.622719288060466e-13
    impact_velocity_xy_mps: 5.459410701291745e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.4210854715202004e-14
  worst_violation: 1.0872582575684956e-05
  forward_simulation:
    pelvis_deviation_m: 9.452375527729154e-06
    swing_foot_deviation_m: 4.059605779231922e-05
    forward_sim_deviation_m: 4.059605779231922e-05
    integrator_steps: 101
  forward_sim_deviation_m: 4.059605779231922e-05
  periodicity_residual: 2.655914954630134e-08
  dynamics_residual_N: 0.41677446794384565
  pair:
    periodicity_a_to_b: 1.9795538985789563e-08
    periodicity_b_to_a: 2.655914954630134e-08
    average_sagittal_velocity_mps: 0.6000000000000001
    average_lateral_velocity_mps: 0.19999999999999976
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.498001805406602e-16
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_m0_20_h_p0_05
step_cost:
  total: 4361.075068246511
  torque: 4218.2698445058495
  posture: 142.80522374066206
problem_key: a4c571b6564a5557
