problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.3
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
iterations: 17
solve_time_s: 13.367771397999604
dynamics_time_s: 4.2501793980409275
cost:
  total: 4693.274160526858
  torque: 4516.592567726287
  posture: 176.6815928005713
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.181037135022158e-06
    stance_foot_height_m: 1.6805227379540488e-06
    rod_closure_m: 1.555420237053795e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0062021010938946e-05
    average_torso_yaw_rad: 4.6980594862436505e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.4540881346234174e-11
    touchdown_foot_height_m: 1.512956426807932e-12
    impact_velocity_xy_mps: 3.4407155943827483e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0880185641326534e-14
  worst_violation: 1.0062021010938946e-05
  forward_simulation:
    pelvis_deviation_m: 4.148524913625311e-06
    swing_foot_deviation_m: 2.8742060730843376e-05
    forward_sim_deviation_m: 2.8742060730843376e-05
    integrator_steps: 103
  forward_sim_deviation_m: 2.8742060730843376e-05
  periodicity_residual: 3.793462233225853e-08
  dynamics_residual_N: 0.5022967708285151
  pair:
    periodicity_a_to_b: 2.0100458186789183e-08
    periodicity_b_to_a: 3.793462233225853e-08
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_m0_30_h_m0_10
step_cost:
  total: 4604.502711063025
  torque: 4436.422902460448
  posture: 168.07980860257678
problem_key: 154924ebe3324cbb
