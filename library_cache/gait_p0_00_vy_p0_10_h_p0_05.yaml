problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.1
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
iterations: 9
solve_time_s: 3.4525545629949193
dynamics_time_s: 0.8848537180165295
cost:
  total: 4186.907406343025
  torque: 4117.255113468725
  posture: 69.65229287430049
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.694246260717681e-06
    stance_foot_height_m: 1.1153423548002084e-06
    rod_closure_m: 1.9315971044875369e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.965395377919767e-06
    average_torso_yaw_rad: 3.01036261879644e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.2723936460163286e-11
    touchdown_foot_height_m: 2.038855195785061e-12
    impact_velocity_xy_mps: 2.7853024248992997e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.552713678800501e-15
  worst_violation: 8.965395377919767e-06
  forward_simulation:
    pelvis_deviation_m: 1.3881671318042427e-05
    swing_foot_deviation_m: 0.00010454069660726292
    forward_sim_deviation_m: 0.00010454069660726292
    integrator_steps: 100
  forward_sim_deviation_m: 0.00010454069660726292
  periodicity_residual: 1.7000183927251555e-08
  dynamics_residual_N: 0.2193224481386995
  pair:
    periodicity_a_to_b: 1.5283756704675966e-08
    periodicity_b_to_a: 1.7000183927251555e-08
    average_sagittal_velocity_mps: 1.734723475976807e-17
    average_lateral_velocity_mps: 0.09999999999999999
    average_sagittal_velocity_error_mps: 1.734723475976807e-17
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_00_vy_m0_10_h_p0_05
step_cost:
  total: 4224.784068195707
  torque: 4154.85793171961
  posture: 69.92613647609679
problem_key: 744c55e7c943bb57
