problem:
  speed_mps: 0.0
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
iterations: 15
solve_time_s: 6.987292908001109
dynamics_time_s: 1.8090180970393703
cost:
  total: 4602.4926803947965
  torque: 4527.88554924904
  posture: 74.60713114575638
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.147971403138499e-08
    stance_foot_height_m: 8.093964563860023e-08
    rod_closure_m: 1.0264689098704594e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 5.80490093998007e-08
    average_torso_yaw_rad: 3.4202711996731425e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.8905597352047434e-11
    touchdown_foot_height_m: 2.577826840877151e-12
    impact_velocity_xy_mps: 1.7697356492589467e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.769962616701378e-15
  worst_violation: 3.4202711996731425e-07
  forward_simulation:
    pelvis_deviation_m: 1.1548627738758206e-07
    swing_foot_deviation_m: 2.8358852432793576e-06
    forward_sim_deviation_m: 2.8358852432793576e-06
    integrator_steps: 113
  forward_sim_deviation_m: 2.8358852432793576e-06
  periodicity_residual: 3.9142362684430054e-09
  dynamics_residual_N: 0.0706778857895074
  pair:
    periodicity_a_to_b: 3.833774631090137e-09
    periodicity_b_to_a: 3.9142362684430054e-09
    average_sagittal_velocity_mps: 3.469446951953614e-17
    average_lateral_velocity_mps: -0.09999999999999999
    average_sagittal_velocity_error_mps: 3.469446951953614e-17
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_00_vy_p0_10_h_p0_10
step_cost:
  total: 4564.836231819683
  torque: 4490.774112188726
  posture: 74.0621196309572
problem_key: e9666fb100ecd94a
