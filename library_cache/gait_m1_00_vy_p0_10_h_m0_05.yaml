problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.1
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
iterations: 14
solve_time_s: 3.4562758529937128
dynamics_time_s: 0.8101176909767673
cost:
  total: 4271.262427480574
  torque: 4128.936360375743
  posture: 142.32606710483057
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.9590288155568736e-07
    stance_foot_height_m: 1.9590460661328413e-07
    rod_closure_m: 8.4529161448188e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.6529658095766523e-07
    average_torso_yaw_rad: 3.064975999562958e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.566045425607728e-11
    touchdown_foot_height_m: 1.567038165894985e-12
    impact_velocity_xy_mps: 2.203905113962179e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.3290705182007514e-14
  worst_violation: 3.064975999562958e-07
  forward_simulation:
    pelvis_deviation_m: 2.632253582585981e-07
    swing_foot_deviation_m: 1.4388819482254425e-06
    forward_sim_deviation_m: 1.4388819482254425e-06
    integrator_steps: 97
  forward_sim_deviation_m: 1.4388819482254425e-06
  periodicity_residual: 4.1642591597224055e-09
  dynamics_residual_N: 0.13248596649329514
  pair:
    periodicity_a_to_b: 4.00686206436518e-09
    periodicity_b_to_a: 4.1642591597224055e-09
    average_sagittal_velocity_mps: -1.0000000000000004
    average_lateral_velocity_mps: 0.09999999999999981
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 1.942890293094024e-16
initial_guess: warm-primal-dual from one step
partner: gait_m1_00_vy_m0_10_h_m0_05
step_cost:
  total: 4258.425905041211
  torque: 4115.858348797139
  posture: 142.56755624407154
problem_key: 6a536af9ca97169c
