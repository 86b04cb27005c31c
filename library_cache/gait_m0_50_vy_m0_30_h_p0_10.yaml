problem:
  speed_mps: -0.5
  lateral_speed_mps: -0.3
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
    stance_foot_drift_m: 4.138726403368764e-06
    stance_foot_height_m: 1.5081057751636928e-06
    rod_closure_m: 3.3288860556979216e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.513371994815472e-05
    average_torso_yaw_rad: 3.1040651959934364e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.60836144287031e-11
    touchdown_foot_height_m: 8.034850562665952e-12
    impact_velocity_xy_mps: 4.391702279615828e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.177280495312516e-12
  worst_violation: 1.513371994815472e-05
  forward_simulation:
    pelvis_deviation_m: 2.985954606271349e-05
    swing_foot_deviation_m: 0.0002454884398984037
    forward_sim_deviation_m: 0.0002454884398984037
    integrator_steps: 101
  forward_sim_deviation_m: 0.0002454884398984037
  periodicity_residual: 1.0377294821228844e-06
  dynamics_residual_N: 0.3841684093595674
  pair:
    periodicity_a_to_b: 4.128373620737591e-08
    periodicity_b_to_a: 1.0377294821228844e-06
    average_sagittal_velocity_mps: -0.4999999999999961
    average_lateral_velocity_mps: -0.30000000000000093
    average_sagittal_velocity_error_mps: 3.885780586188048e-15
    average_lateral_velocity_error_mps: 9.43689570931383e-16
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_p0_30_h_p0_10
step_cost:
  total: 4629.7481336183255
  torque: 4489.848515071938
  posture: 139.89961854638736
problem_key: 584aba488ef442c8
