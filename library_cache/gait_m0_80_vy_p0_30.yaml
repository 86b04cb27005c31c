problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.3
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
iterations: 16
solve_time_s: 22.124562359000265
dynamics_time_s: 7.487492053078313
cost:
  total: 3962.1846717859853
  torque: 3794.3315697344724
  posture: 167.8531020515129
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.8222229016133804e-06
    stance_foot_height_m: 1.3904276544365879e-06
    rod_closure_m: 2.3136947913116046e-10
    friction_cone_N: 2.246051494116363e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1118228043739134e-05
    average_torso_yaw_rad: 4.65509269401013e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.823648114212511e-11
    touchdown_foot_height_m: 7.52093526346087e-12
    impact_velocity_xy_mps: 1.4545099183242705e-09
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.890355036010988e-12
  worst_violation: 1.1118228043739134e-05
  forward_simulation:
    pelvis_deviation_m: 1.3310397981827511e-05
    swing_foot_deviation_m: 0.00020340910466611135
    forward_sim_deviation_m: 0.00020340910466611135
    integrator_steps: 101
  forward_sim_deviation_m: 0.00020340910466611135
  periodicity_residual: 3.867075333841008e-07
  dynamics_residual_N: 0.47036147225058755
  pair:
    periodicity_a_to_b: 3.867075333841008e-07
    periodicity_b_to_a: 2.2926387677202342e-08
    average_sagittal_velocity_mps: -0.7999999999999979
    average_lateral_velocity_mps: 0.2999999999999996
    average_sagittal_velocity_error_mps: 2.1094237467877974e-15
    average_lateral_velocity_error_mps: 3.885780586188048e-16
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_m0_30
step_cost:
  total: 4025.2916730988222
  torque: 3853.4314331990595
  posture: 171.86023989976292
problem_key: e457adc5a5545158
