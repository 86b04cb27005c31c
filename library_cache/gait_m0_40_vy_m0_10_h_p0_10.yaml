problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.1
  step_height_m: 0.1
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
iterations: 18
solve_time_s: 7.438608522999857
dynamics_time_s: 1.5446047910154448
cost:
  total: 4567.161606429475
  torque: 4449.661601757312
  posture: 117.50000467216191
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1952807917048336e-07
    stance_foot_height_m: 1.1318342481303478e-07
    rod_closure_m: 1.308447794556855e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.610101951989748e-07
    average_torso_yaw_rad: 3.5962781064625797e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.5650699120243678e-10
    touchdown_foot_height_m: 1.3856887859375888e-11
    impact_velocity_xy_mps: 7.215076626432282e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.7763568394002505e-15
  worst_violation: 3.5962781064625797e-07
  forward_simulation:
    pelvis_deviation_m: 1.2651566368681054e-07
    swing_foot_deviation_m: 2.2905450823741876e-06
    forward_sim_deviation_m: 2.2905450823741876e-06
    integrator_steps: 109
  forward_sim_deviation_m: 2.2905450823741876e-06
  periodicity_residual: 3.627085298774091e-09
  dynamics_residual_N: 0.0768203580877298
  pair:
    periodicity_a_to_b: 3.627085298774091e-09
    periodicity_b_to_a: 3.5911920104325645e-09
    average_sagittal_velocity_mps: -0.39999999999999997
    average_lateral_velocity_mps: -0.10000000000000005
    average_sagittal_velocity_error_mps: 5.551115123125783e-17
    average_lateral_velocity_error_mps: 4.163336342344337e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_p0_10_h_p0_10
step_cost:
  total: 4530.58282972848
  torque: 4417.189846167143
  posture: 113.39298356133689
problem_key: 74207ab2da5186a2
