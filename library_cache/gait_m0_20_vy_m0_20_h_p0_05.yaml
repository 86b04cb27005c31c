problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.2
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
iterations: 11
solve_time_s: 8.966413878995809
dynamics_time_s: 2.4793545720458496
cost:
  total: 4259.372905595078
  torque: 4178.813146388351
  posture: 80.5597592067266
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.7480839483738926e-06
    stance_foot_height_m: 1.0866611408685833e-06
    rod_closure_m: 1.6786616541253352e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.957542387428615e-06
    average_torso_yaw_rad: 3.176527882337775e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.005512791801903e-11
    touchdown_foot_height_m: 2.7915586509053014e-12
    impact_velocity_xy_mps: 4.108805309877006e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2434497875801753e-14
  worst_violation: 8.957542387428615e-06
  forward_simulation:
    pelvis_deviation_m: 1.581194776665212e-05
    swing_foot_deviation_m: 0.0001332848773537751
    forward_sim_deviation_m: 0.0001332848773537751
    integrator_steps: 99
  forward_sim_deviation_m: 0.0001332848773537751
  periodicity_residual: 1.8178466953955308e-08
  dynamics_residual_N: 0.18351172293364826
  pair:
    periodicity_a_to_b: 1.8178466953955308e-08
    periodicity_b_to_a: 1.7035214905369855e-08
    average_sagittal_velocity_mps: -0.2000000000000001
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_p0_20_h_p0_05
step_cost:
  total: 4171.672244762953
  torque: 4091.589795028006
  posture: 80.08244973494666
problem_key: 907272eb712de309
