problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.1
  step_height_m: -0.05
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
solve_time_s: 3.23796696899808
dynamics_time_s: 0.7180352019859129
cost:
  total: 4167.362049885375
  torque: 4028.8629376845242
  posture: 138.49911220085087
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2161895102114073e-07
    stance_foot_height_m: 8.788695812084191e-08
    rod_closure_m: 5.298284033727896e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3443011449349318e-07
    average_torso_yaw_rad: 3.932033718973471e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.1898719515151404e-12
    touchdown_foot_height_m: 2.068692439571862e-13
    impact_velocity_xy_mps: 1.071410928726868e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.3322676295501878e-15
  worst_violation: 3.932033718973471e-07
  forward_simulation:
    pelvis_deviation_m: 2.519062723454232e-07
    swing_foot_deviation_m: 2.490174752155327e-06
    forward_sim_deviation_m: 2.490174752155327e-06
    integrator_steps: 105
  forward_sim_deviation_m: 2.490174752155327e-06
  periodicity_residual: 4.44998948800901e-09
  dynamics_residual_N: 0.09564280536421066
  pair:
    periodicity_a_to_b: 4.44998948800901e-09
    periodicity_b_to_a: 4.43839365260601e-09
    average_sagittal_velocity_mps: 0.6
    average_lateral_velocity_mps: -0.10000000000000009
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_60_vy_p0_10_h_m0_05
step_cost:
  total: 4196.43374090505
  torque: 4055.5954551042414
  posture: 140.8382858008087
problem_key: 430edfb82976ffb1
