problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.2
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
iterations: 15
solve_time_s: 3.939461351998034
dynamics_time_s: 0.9413227270488278
cost:
  total: 4331.727895728211
  torque: 4177.2385852215075
  posture: 154.48931050670356
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3889815586587417e-07
    stance_foot_height_m: 1.1948623803575975e-07
    rod_closure_m: 7.423306414011677e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.178621276121482e-07
    average_torso_yaw_rad: 4.2992910059304335e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.4799418081793965e-13
    touchdown_foot_height_m: 1.621341949586963e-13
    impact_velocity_xy_mps: 9.828134400063915e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.864375403532904e-14
  worst_violation: 4.2992910059304335e-07
  forward_simulation:
    pelvis_deviation_m: 6.007626368935895e-07
    swing_foot_deviation_m: 9.880100841581108e-06
    forward_sim_deviation_m: 9.880100841581108e-06
    integrator_steps: 103
  forward_sim_deviation_m: 9.880100841581108e-06
  periodicity_residual: 4.378336804222727e-09
  dynamics_residual_N: 0.19942494758106832
  pair:
    periodicity_a_to_b: 4.374256290518019e-09
    periodicity_b_to_a: 4.378336804222727e-09
    average_sagittal_velocity_mps: 0.7999999999999999
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_m0_20_h_m0_05
step_cost:
  total: 4273.787593329744
  torque: 4123.860426023835
  posture: 149.927167305908
problem_key: f6d97549d2e2aac3
