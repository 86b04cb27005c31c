problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.3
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
iterations: 12
solve_time_s: 5.901028052001493
dynamics_time_s: 1.5645010220323456
cost:
  total: 3959.3082810588458
  torque: 3859.9891568705225
  posture: 99.31912418832331
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.7428376954130584e-06
    stance_foot_height_m: 3.8538508691926543e-07
    rod_closure_m: 1.513655867313446e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.33198873988126e-06
    average_torso_yaw_rad: 2.925252896247214e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.386317611838898e-11
    touchdown_foot_height_m: 7.83747372556931e-12
    impact_velocity_xy_mps: 3.180290406024078e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.709077324107966e-12
  worst_violation: 9.33198873988126e-06
  forward_simulation:
    pelvis_deviation_m: 1.1258613669192027e-05
    swing_foot_deviation_m: 0.00011130426749734986
    forward_sim_deviation_m: 0.00011130426749734986
    integrator_steps: 100
  forward_sim_deviation_m: 0.00011130426749734986
  periodicity_residual: 1.8412652624810733e-08
  dynamics_residual_N: 0.11155578030813373
  pair:
    periodicity_a_to_b: 1.8412652624810733e-08
    periodicity_b_to_a: 1.5434648059642342e-08
    average_sagittal_velocity_mps: -0.19999999999999948
    average_lateral_velocity_mps: -0.29999999999999943
    average_sagittal_velocity_error_mps: 5.273559366969494e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-16
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_p0_30
step_cost:
  total: 3950.5866354116893
  torque: 3849.882447452245
  posture: 100.70418795944457
problem_key: 0671ae8607c8757e
