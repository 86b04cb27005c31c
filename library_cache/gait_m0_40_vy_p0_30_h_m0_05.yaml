problem:
  speed_mps: -0.4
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
iterations: 20
solve_time_s: 10.590663128001324
dynamics_time_s: 2.784066439009621
cost:
  total: 4142.406650466334
  torque: 4035.5741047585425
  posture: 106.83254570779121
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.34683788700319e-08
    stance_foot_height_m: 7.841235825922777e-08
    rod_closure_m: 4.9133808133206e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.459587858729957e-08
    average_torso_yaw_rad: 3.145717243901178e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.352591931330393e-12
    touchdown_foot_height_m: 5.469999453389107e-13
    impact_velocity_xy_mps: 1.1878668838491424e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.2426505097428162e-14
  worst_violation: 3.145717243901178e-07
  forward_simulation:
    pelvis_deviation_m: 1.1742442413687719e-07
    swing_foot_deviation_m: 1.6633854366118665e-06
    forward_sim_deviation_m: 1.6633854366118665e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.6633854366118665e-06
  periodicity_residual: 4.110548901259392e-09
  dynamics_residual_N: 0.04812627904394606
  pair:
    periodicity_a_to_b: 3.785782881626787e-09
    periodicity_b_to_a: 4.110548901259392e-09
    average_sagittal_velocity_mps: -0.39999999999999963
    average_lateral_velocity_mps: 0.30000000000000016
    average_sagittal_velocity_error_mps: 3.885780586188048e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_m0_30_h_m0_05
step_cost:
  total: 4035.2631338234223
  torque: 3931.1091858113646
  posture: 104.15394801205757
problem_key: 4748fcd7baee6bd6
