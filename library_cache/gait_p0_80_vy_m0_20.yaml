problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.2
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
iterations: 11
solve_time_s: 9.118101705003937
dynamics_time_s: 2.5065647319788695
cost:
  total: 4040.8746074354567
  torque: 3894.1316785753133
  posture: 146.74292886014356
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.592218112308642e-06
    stance_foot_height_m: 1.257210521340979e-06
    rod_closure_m: 1.2816481209654285e-10
    friction_cone_N: 5.027951702717846e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.55848514992645e-06
    average_torso_yaw_rad: 5.726144901632962e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.627002470091212e-10
    touchdown_foot_height_m: 3.719225621923172e-11
    impact_velocity_xy_mps: 1.3355806738335474e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.260236690673992e-13
  worst_violation: 9.55848514992645e-06
  forward_simulation:
    pelvis_deviation_m: 9.257684183306431e-06
    swing_foot_deviation_m: 6.664068413701467e-05
    forward_sim_deviation_m: 6.664068413701467e-05
    integrator_steps: 101
  forward_sim_deviation_m: 6.664068413701467e-05
  periodicity_residual: 3.293331207743222e-08
  dynamics_residual_N: 0.6229508870271729
  pair:
    periodicity_a_to_b: 3.293331207743222e-08
    periodicity_b_to_a: 2.1983812548143078e-08
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: -0.19999999999999937
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 6.38378239159465e-16
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_p0_20
step_cost:
  total: 4021.0937544120557
  torque: 3871.43813116814
  posture: 149.6556232439156
problem_key: d00f90206e8d330e
