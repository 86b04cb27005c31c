problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.2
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
iterations: 15
solve_time_s: 4.316818692997913
dynamics_time_s: 1.0271128290332854
cost:
  total: 4648.658129476741
  torque: 4486.207473173834
  posture: 162.4506563029074
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5441925942799584e-07
    stance_foot_height_m: 1.5441918416181366e-07
    rod_closure_m: 1.0822043261526915e-10
    friction_cone_N: 4.081343732633639e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.540360678111979e-07
    average_torso_yaw_rad: 5.749593153274099e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.036304152503223e-12
    touchdown_foot_height_m: 6.278380593194299e-13
    impact_velocity_xy_mps: 6.124191865436446e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.661338147750939e-16
  worst_violation: 5.749593153274099e-07
  forward_simulation:
    pelvis_deviation_m: 4.891473674522372e-07
    swing_foot_deviation_m: 6.911707126579957e-06
    forward_sim_deviation_m: 6.911707126579957e-06
    integrator_steps: 104
  forward_sim_deviation_m: 6.911707126579957e-06
  periodicity_residual: 4.023297250910218e-09
  dynamics_residual_N: 0.13468366794286624
  pair:
    periodicity_a_to_b: 3.844104146111249e-09
    periodicity_b_to_a: 4.023297250910218e-09
    average_sagittal_velocity_mps: 0.9999999999999999
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_20_h_p0_05
step_cost:
  total: 4625.026082211998
  torque: 4460.032325509884
  posture: 164.99375670211433
problem_key: 2f9ab97e23d10c0c
