problem:
  speed_mps: 1.0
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
iterations: 12
solve_time_s: 3.0910162219952326
dynamics_time_s: 0.6806839299752028
cost:
  total: 5042.811628671887
  torque: 4887.615185402029
  posture: 155.19644326985787
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3714610568732466e-07
    stance_foot_height_m: 1.3714431534861404e-07
    rod_closure_m: 1.4507695045296032e-10
    friction_cone_N: 7.744297333626993e-10
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.6546100902368204e-07
    average_torso_yaw_rad: 5.71505307095637e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0957977500789797e-11
    touchdown_foot_height_m: 1.0334094691089035e-12
    impact_velocity_xy_mps: 6.475260432015073e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.037215420448774e-14
  worst_violation: 5.71505307095637e-07
  forward_simulation:
    pelvis_deviation_m: 5.018001126563913e-07
    swing_foot_deviation_m: 8.573091213031051e-06
    forward_sim_deviation_m: 8.573091213031051e-06
    integrator_steps: 105
  forward_sim_deviation_m: 8.573091213031051e-06
  periodicity_residual: 3.753166666342622e-09
  dynamics_residual_N: 0.1491895407708057
  pair:
    periodicity_a_to_b: 3.4983269614485835e-09
    periodicity_b_to_a: 3.753166666342622e-09
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: -0.10000000000000005
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 4.163336342344337e-17
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_p0_10_h_p0_10
step_cost:
  total: 5031.774552837763
  torque: 4874.911875833746
  posture: 156.86267700401658
problem_key: 0867f1f951a54f9d
