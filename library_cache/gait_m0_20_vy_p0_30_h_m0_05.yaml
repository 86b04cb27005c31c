problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.3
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
iterations: 10
solve_time_s: 4.158005206998496
dynamics_time_s: 0.9098344170124619
cost:
  total: 4244.997341075043
  torque: 4136.126988891366
  posture: 108.87035218367649
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.547885670979639e-08
    stance_foot_height_m: 5.0606157875332514e-08
    rod_closure_m: 4.692168875664038e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.157866094538265e-08
    average_torso_yaw_rad: 3.213185782864039e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.529341659865783e-11
    touchdown_foot_height_m: 7.825275150086242e-12
    impact_velocity_xy_mps: 1.6580990920556093e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.438494264988549e-14
  worst_violation: 3.213185782864039e-07
  forward_simulation:
    pelvis_deviation_m: 1.1871401066120981e-07
    swing_foot_deviation_m: 1.4810356230744697e-06
    forward_sim_deviation_m: 1.4810356230744697e-06
    integrator_steps: 110
  forward_sim_deviation_m: 1.4810356230744697e-06
  periodicity_residual: 4.216499802089935e-09
  dynamics_residual_N: 0.03220764825283595
  pair:
    periodicity_a_to_b: 3.946430585100025e-09
    periodicity_b_to_a: 4.216499802089935e-09
    average_sagittal_velocity_mps: -0.2000000000000001
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_30_h_m0_05
step_cost:
  total: 4088.570568040266
  torque: 3982.750328182816
  posture: 105.82023985745016
problem_key: 68ad234850f58d18
