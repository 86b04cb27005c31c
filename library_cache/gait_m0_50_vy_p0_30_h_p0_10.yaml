problem:
  speed_mps: -0.5
  lateral_speed_mps: 0.3
  step_height_m: 0.1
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
iterations: 10
solve_time_s: 2.5463724650035147
dynamics_time_s: 0.6891003100026865
cost:
  total: 4710.543943182658
  torque: 4562.937961109714
  posture: 147.6059820729441
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.801771217059157e-06
    stance_foot_height_m: 1.7952452450800682e-06
    rod_closure_m: 4.1411218898446123e-10
    friction_cone_N: 1.9684661911354242e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5376866918897322e-05
    average_torso_yaw_rad: 3.066982841408032e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.023199611193871e-12
    touchdown_foot_height_m: 9.259398803251884e-13
    impact_velocity_xy_mps: 1.7916779171400776e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.262457136723242e-14
  worst_violation: 1.5376866918897322e-05
  forward_simulation:
    pelvis_deviation_m: 2.147210549217616e-05
    swing_foot_deviation_m: 0.00022595544151034997
    forward_sim_deviation_m: 0.00022595544151034997
    integrator_steps: 102
  forward_sim_deviation_m: 0.00022595544151034997
  periodicity_residual: 1.0377294821228844e-06
  dynamics_residual_N: 0.24638190605018906
  pair:
    periodicity_a_to_b: 1.0377294821228844e-06
    periodicity_b_to_a: 4.128373620737591e-08
    average_sagittal_velocity_mps: -0.4999999999999961
    average_lateral_velocity_mps: 0.30000000000000093
    average_sagittal_velocity_error_mps: 3.885780586188048e-15
    average_lateral_velocity_error_mps: 9.43689570931383e-16
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_m0_30_h_p0_10
step_cost:
  total: 4791.339752746991
  torque: 4636.02740714749
  posture: 155.31234559950084
problem_key: bf81ee1f1f5e4784
