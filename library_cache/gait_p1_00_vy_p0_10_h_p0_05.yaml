problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.1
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
iterations: 12
solve_time_s: 2.8762941060049343
dynamics_time_s: 0.6694633339502616
cost:
  total: 4618.800829121292
  torque: 4470.786490825738
  posture: 148.01433829555424
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7060858779199828e-07
    stance_foot_height_m: 1.706080405006194e-07
    rod_closure_m: 1.07792885728486e-10
    friction_cone_N: 2.214275041843693e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 3.3503028468162555e-06
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.8003215022837675e-07
    average_torso_yaw_rad: 5.757938855138062e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.743109893556548e-11
    touchdown_foot_height_m: 1.7685922171217783e-12
    impact_velocity_xy_mps: 1.7707907622871444e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.042011087472929e-14
  worst_violation: 3.3503028468162555e-06
  forward_simulation:
    pelvis_deviation_m: 6.865499736371171e-07
    swing_foot_deviation_m: 1.1604220845500342e-05
    forward_sim_deviation_m: 1.1604220845500342e-05
    integrator_steps: 101
  forward_sim_deviation_m: 1.1604220845500342e-05
  periodicity_residual: 4.054116597984603e-09
  dynamics_residual_N: 0.2556716563359327
  pair:
    periodicity_a_to_b: 4.054116597984603e-09
    periodicity_b_to_a: 3.949842675154969e-09
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: 0.10000000000000005
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 4.163336342344337e-17
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_m0_10_h_p0_05
step_cost:
  total: 4630.070717318419
  torque: 4483.348781825583
  posture: 146.72193549283685
problem_key: cc44125bf0eb5fcc
