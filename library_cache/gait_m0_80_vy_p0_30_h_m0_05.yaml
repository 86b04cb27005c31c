problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.3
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
iterations: 18
solve_time_s: 18.694566770005622
dynamics_time_s: 6.276444661009009
cost:
  total: 4214.687278114506
  torque: 4040.27538802277
  posture: 174.41189009173598
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.4499300783492606e-06
    stance_foot_height_m: 2.225032509711733e-06
    rod_closure_m: 1.402414850915079e-10
    friction_cone_N: 2.8080796294859792e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2966968229724123e-05
    average_torso_yaw_rad: 4.608222607779995e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.33930747624912e-11
    touchdown_foot_height_m: 6.903401461588743e-12
    impact_velocity_xy_mps: 9.251124172271474e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.3655743202889425e-13
  worst_violation: 1.2966968229724123e-05
  forward_simulation:
    pelvis_deviation_m: 1.2880951175815517e-05
    swing_foot_deviation_m: 0.00017259871946265646
    forward_sim_deviation_m: 0.00017259871946265646
    integrator_steps: 98
  forward_sim_deviation_m: 0.00017259871946265646
  periodicity_residual: 1.2958052541534038e-06
  dynamics_residual_N: 0.40202919548395855
  pair:
    periodicity_a_to_b: 1.2958052541534038e-06
    periodicity_b_to_a: 2.2275774946844962e-08
    average_sagittal_velocity_mps: -0.8000000000000003
    average_lateral_velocity_mps: 0.2999999999999996
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 3.885780586188048e-16
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_m0_30_h_m0_05
step_cost:
  total: 4171.002084880576
  torque: 3996.1820197384736
  posture: 174.8200651421024
problem_key: 3e40da2015e46422
