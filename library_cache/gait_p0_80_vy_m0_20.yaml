problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.2
  step_height_m: 0.0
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
solve_time_s: 3.466852400000789
dynamics_time_s: 0.7711465269894688
cost:
  total: 4032.820012679338
  torque: 3883.5373523170238
  posture: 149.28266036231415
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.652807739283002e-07
    stance_foot_height_m: 1.2977098321625968e-07
    rod_closure_m: 5.3685722534169145e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.444179131016399e-07
    average_torso_yaw_rad: 5.025333485865306e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.1159145125941496e-13
    touchdown_foot_height_m: 6.222383719389768e-13
    impact_velocity_xy_mps: 6.294792812000516e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.661338147750939e-16
  worst_violation: 5.025333485865306e-07
  forward_simulation:
    pelvis_deviation_m: 3.8295521863569246e-07
    swing_foot_deviation_m: 4.572221805797637e-06
    forward_sim_deviation_m: 4.572221805797637e-06
    integrator_steps: 104
  forward_sim_deviation_m: 4.572221805797637e-06
  periodicity_residual: 4.234835593308617e-09
  dynamics_residual_N: 0.1272229231831048
  pair:
    periodicity_a_to_b: 4.234835593308617e-09
    periodicity_b_to_a: 4.225180649797267e-09
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: -0.2000000000000001
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_p0_20
step_cost:
  total: 4011.254135099937
  torque: 3859.690814295893
  posture: 151.56332080404394
problem_key: a837af2c3daa6f4e
