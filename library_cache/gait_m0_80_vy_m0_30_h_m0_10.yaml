problem:
  speed_mps: -0.8
  lateral_speed_mps: -0.3
  step_height_m: -0.1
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
iterations: 21
solve_time_s: 15.478571710002143
dynamics_time_s: 3.7337625039654085
cost:
  total: 4477.448111563325
  torque: 4292.92353014779
  posture: 184.5245814155349
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.659146295074354e-07
    stance_foot_height_m: 1.659146371540965e-07
    rod_closure_m: 8.590461675339611e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1656177226245961e-07
    average_torso_yaw_rad: 4.231732980870817e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.772537090536188e-13
    touchdown_foot_height_m: 8.601175327527244e-13
    impact_velocity_xy_mps: 6.4643845831824365e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.7763568394002505e-14
  worst_violation: 4.231732980870817e-07
  forward_simulation:
    pelvis_deviation_m: 1.9144640807674865e-07
    swing_foot_deviation_m: 2.0528125092499463e-06
    forward_sim_deviation_m: 2.0528125092499463e-06
    integrator_steps: 96
  forward_sim_deviation_m: 2.0528125092499463e-06
  periodicity_residual: 3.951255544976107e-09
  dynamics_residual_N: 0.11928632616926471
  pair:
    periodicity_a_to_b: 3.951255544976107e-09
    periodicity_b_to_a: 3.5445032464664905e-09
    average_sagittal_velocity_mps: -0.8000000000000003
    average_lateral_velocity_mps: -0.29999999999999993
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_p0_30_h_m0_10
step_cost:
  total: 4520.06268797072
  torque: 4336.380851271167
  posture: 183.68183669955314
problem_key: a95620e558fb9d1a
