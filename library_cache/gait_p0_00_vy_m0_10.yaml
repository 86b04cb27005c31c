problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.1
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
iterations: 19
solve_time_s: 8.105749825001112
dynamics_time_s: 1.97050619401125
cost:
  total: 3753.1007373375533
  torque: 3691.9350786838913
  posture: 61.165658653661566
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.019235484517772e-08
    stance_foot_height_m: 3.55666590970416e-08
    rod_closure_m: 2.5588420271560608e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 4.26290702058432e-08
    average_torso_yaw_rad: 2.7946646012729415e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.184703514827242e-13
    touchdown_foot_height_m: 2.5826563110342704e-13
    impact_velocity_xy_mps: 8.87677951977306e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.440892098500626e-16
  worst_violation: 2.7946646012729415e-07
  forward_simulation:
    pelvis_deviation_m: 7.517441343491345e-08
    swing_foot_deviation_m: 1.3161616071495193e-06
    forward_sim_deviation_m: 1.3161616071495193e-06
    integrator_steps: 110
  forward_sim_deviation_m: 1.3161616071495193e-06
  periodicity_residual: 4.170164547012689e-09
  dynamics_residual_N: 0.01743858653026109
  pair:
    periodicity_a_to_b: 4.170164547012689e-09
    periodicity_b_to_a: 4.092092109608814e-09
    average_sagittal_velocity_mps: -1.734723475976807e-17
    average_lateral_velocity_mps: -0.10000000000000003
    average_sagittal_velocity_error_mps: 1.734723475976807e-17
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_00_vy_p0_10
step_cost:
  total: 3750.8146871310237
  torque: 3689.46339393358
  posture: 61.351293197443724
problem_key: 7c8c067da55beaea
