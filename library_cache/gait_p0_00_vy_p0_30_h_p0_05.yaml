problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.3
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
iterations: 9
solve_time_s: 3.7000710490028723
dynamics_time_s: 0.9272292740206467
cost:
  total: 4423.306508248484
  torque: 4309.1100432198
  posture: 114.1964650286834
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.130549619678185e-08
    stance_foot_height_m: 7.029575564004853e-08
    rod_closure_m: 5.750422360506491e-11
    friction_cone_N: 3.049282374008596e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.652000542479127e-08
    average_torso_yaw_rad: 3.3632935012972015e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.108326300195372e-11
    touchdown_foot_height_m: 6.045497435991365e-12
    impact_velocity_xy_mps: 2.768411476623822e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.196643033083092e-14
  worst_violation: 3.3632935012972015e-07
  forward_simulation:
    pelvis_deviation_m: 5.9397764845997685e-08
    swing_foot_deviation_m: 2.5119991550273137e-06
    forward_sim_deviation_m: 2.5119991550273137e-06
    integrator_steps: 112
  forward_sim_deviation_m: 2.5119991550273137e-06
  periodicity_residual: 3.949061744279447e-09
  dynamics_residual_N: 0.034783796465835515
  pair:
    periodicity_a_to_b: 3.949061744279447e-09
    periodicity_b_to_a: 3.93156351918833e-09
    average_sagittal_velocity_mps: 1.734723475976807e-17
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 1.734723475976807e-17
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_m0_30_h_p0_05
step_cost:
  total: 4603.464742012172
  torque: 4487.539397308195
  posture: 115.9253447039769
problem_key: 1447b7c6afe45ca5
