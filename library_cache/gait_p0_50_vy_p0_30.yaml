problem:
  speed_mps: 0.5
  lateral_speed_mps: 0.3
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
iterations: 14
solve_time_s: 3.9420266109955264
dynamics_time_s: 1.0519182110147085
cost:
  total: 3904.3713525398953
  torque: 3761.722655007593
  posture: 142.64869753230215
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 6.356885286218361e-06
    stance_foot_height_m: 7.762510184777804e-07
    rod_closure_m: 1.3470657922454166e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0744588183090965e-05
    average_torso_yaw_rad: 3.243214089356048e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.731445106336264e-11
    touchdown_foot_height_m: 2.5403290582204363e-12
    impact_velocity_xy_mps: 1.3201523207939658e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.169375790117556e-12
  worst_violation: 1.0744588183090965e-05
  forward_simulation:
    pelvis_deviation_m: 8.978658807045738e-06
    swing_foot_deviation_m: 0.00016347220765701174
    forward_sim_deviation_m: 0.00016347220765701174
    integrator_steps: 100
  forward_sim_deviation_m: 0.00016347220765701174
  periodicity_residual: 6.351733228271428e-08
  dynamics_residual_N: 0.5496293756218762
  pair:
    periodicity_a_to_b: 2.1581501252754265e-08
    periodicity_b_to_a: 6.351733228271428e-08
    average_sagittal_velocity_mps: 0.4999999999999941
    average_lateral_velocity_mps: 0.3000000000000012
    average_sagittal_velocity_error_mps: 5.88418203051333e-15
    average_lateral_velocity_error_mps: 1.2212453270876722e-15
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_m0_30
step_cost:
  total: 3929.6219917251515
  torque: 3791.5082717267583
  posture: 138.11371999839332
problem_key: 15ef1167ae2de8c5
