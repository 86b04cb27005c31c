problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.1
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
iterations: 13
solve_time_s: 7.731663790000312
dynamics_time_s: 2.0276935020374367
cost:
  total: 4046.2726677131436
  torque: 3910.87236046784
  posture: 135.40030724530408
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.9914851350509863e-06
    stance_foot_height_m: 1.3799429436842092e-06
    rod_closure_m: 2.0226531560751937e-10
    friction_cone_N: 1.4831950566252021e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0757318681544246e-05
    average_torso_yaw_rad: 2.629303686222089e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.103606101985285e-11
    touchdown_foot_height_m: 3.750395827228914e-12
    impact_velocity_xy_mps: 4.1287459562333595e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1324274851176597e-14
  worst_violation: 1.0757318681544246e-05
  forward_simulation:
    pelvis_deviation_m: 1.5863424388555738e-05
    swing_foot_deviation_m: 0.00022355390788126892
    forward_sim_deviation_m: 0.00022355390788126892
    integrator_steps: 104
  forward_sim_deviation_m: 0.00022355390788126892
  periodicity_residual: 5.245130587638869e-07
  dynamics_residual_N: 0.42884975993693963
  pair:
    periodicity_a_to_b: 5.245130587638869e-07
    periodicity_b_to_a: 3.534732151422304e-08
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: 0.09999999999999996
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 4.163336342344337e-17
initial_guess: warm-primal-dual from one step
partner: gait_m1_00_vy_m0_10
step_cost:
  total: 4062.2208871901275
  torque: 3925.2580884703125
  posture: 136.96279871981497
problem_key: aa7e713a0d6b9c09
