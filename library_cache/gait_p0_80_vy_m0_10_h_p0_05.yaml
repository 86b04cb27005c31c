problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.1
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
iterations: 13
solve_time_s: 3.8802189389971318
dynamics_time_s: 0.9472659669918357
cost:
  total: 4436.869069796245
  torque: 4293.582700022898
  posture: 143.2863697733457
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3809567466632755e-07
    stance_foot_height_m: 1.3809508531137382e-07
    rod_closure_m: 8.465139700319924e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5866466882733497e-07
    average_torso_yaw_rad: 5.205406990236965e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.582128933522964e-12
    touchdown_foot_height_m: 6.35463903719824e-13
    impact_velocity_xy_mps: 1.0597675081241986e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.440892098500626e-16
  worst_violation: 5.205406990236965e-07
  forward_simulation:
    pelvis_deviation_m: 4.0253030278981537e-07
    swing_foot_deviation_m: 5.562873654936018e-06
    forward_sim_deviation_m: 5.562873654936018e-06
    integrator_steps: 104
  forward_sim_deviation_m: 5.562873654936018e-06
  periodicity_residual: 4.078435367205202e-09
  dynamics_residual_N: 0.09644785303961179
  pair:
    periodicity_a_to_b: 3.9909386906344935e-09
    periodicity_b_to_a: 4.078435367205202e-09
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: -0.10000000000000002
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_80_vy_p0_10_h_p0_05
step_cost:
  total: 4427.204746951959
  torque: 4282.4355363332015
  posture: 144.7692106187576
problem_key: 1cee764d78cc7887
