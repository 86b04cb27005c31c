problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.1
  step_height_m: -0.1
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
iterations: 10
solve_time_s: 9.929029058999731
dynamics_time_s: 3.0026507770089665
cost:
  total: 4304.063267936517
  torque: 4226.369605374168
  posture: 77.69366256234937
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.9525401677988885e-06
    stance_foot_height_m: 1.3554538280946549e-06
    rod_closure_m: 1.0043299525364091e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.477986069754193e-06
    average_torso_yaw_rad: 2.6475511194197845e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.36813039291235e-12
    touchdown_foot_height_m: 7.984723993104126e-13
    impact_velocity_xy_mps: 5.822772819463751e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.550315845288424e-14
  worst_violation: 9.477986069754193e-06
  forward_simulation:
    pelvis_deviation_m: 9.554913608226329e-06
    swing_foot_deviation_m: 8.886559465896616e-05
    forward_sim_deviation_m: 8.886559465896616e-05
    integrator_steps: 99
  forward_sim_deviation_m: 8.886559465896616e-05
  periodicity_residual: 1.8111024929767794e-08
  dynamics_residual_N: 0.14243312822833687
  pair:
    periodicity_a_to_b: 1.7545452202227807e-08
    periodicity_b_to_a: 1.8111024929767794e-08
    average_sagittal_velocity_mps: -0.19999999999999998
    average_lateral_velocity_mps: -0.10000000000000002
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_20_vy_p0_10_h_m0_10
step_cost:
  total: 4336.854872361462
  torque: 4257.9088853078565
  posture: 78.9459870536061
problem_key: ba4d678872707016
