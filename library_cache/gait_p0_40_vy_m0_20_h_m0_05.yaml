problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.2
  step_height_m: -0.05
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
solve_time_s: 7.914726975999656
dynamics_time_s: 2.062188246018195
cost:
  total: 4139.327569485063
  torque: 4040.136376470117
  posture: 99.1911930149459
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.7390386423002964e-06
    stance_foot_height_m: 5.252136669256502e-07
    rod_closure_m: 1.2054901521452166e-10
    friction_cone_N: 1.4973915495122305e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.799703109020696e-06
    average_torso_yaw_rad: 2.653736771803428e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.1572226591522e-11
    touchdown_foot_height_m: 3.54411638925356e-12
    impact_velocity_xy_mps: 5.274560822832175e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.88640247656258e-13
  worst_violation: 9.799703109020696e-06
  forward_simulation:
    pelvis_deviation_m: 9.083107446025804e-06
    swing_foot_deviation_m: 4.524939668270978e-05
    forward_sim_deviation_m: 4.524939668270978e-05
    integrator_steps: 100
  forward_sim_deviation_m: 4.524939668270978e-05
  periodicity_residual: 2.8922134687192624e-08
  dynamics_residual_N: 0.35474684826954217
  pair:
    periodicity_a_to_b: 2.8922134687192624e-08
    periodicity_b_to_a: 1.8854001582191415e-08
    average_sagittal_velocity_mps: 0.4000000000000024
    average_lateral_velocity_mps: -0.20000000000000032
    average_sagittal_velocity_error_mps: 2.3869795029440866e-15
    average_lateral_velocity_error_mps: 3.0531133177191805e-16
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_20_h_m0_05
step_cost:
  total: 4213.956927939456
  torque: 4111.199297444002
  posture: 102.75763049545485
problem_key: 94f7ce77c832c230
