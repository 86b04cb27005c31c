problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.2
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
iterations: 13
solve_time_s: 6.625124584999867
dynamics_time_s: 1.638388517043495
cost:
  total: 4924.76549507627
  torque: 4775.679643312021
  posture: 149.08585176424904
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0283472187271334e-07
    stance_foot_height_m: 2.0283841455082108e-07
    rod_closure_m: 1.6908940914106552e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4756393844031748e-07
    average_torso_yaw_rad: 1.9063940292270848e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.07282667660513e-11
    touchdown_foot_height_m: 5.883030174125281e-12
    impact_velocity_xy_mps: 1.1402156996354051e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.439293542825908e-14
  worst_violation: 2.0283841455082108e-07
  forward_simulation:
    pelvis_deviation_m: 4.3138204974482234e-07
    swing_foot_deviation_m: 3.871072161732629e-06
    forward_sim_deviation_m: 3.871072161732629e-06
    integrator_steps: 105
  forward_sim_deviation_m: 3.871072161732629e-06
  periodicity_residual: 4.0464167572196175e-09
  dynamics_residual_N: 0.06428434684090689
  pair:
    periodicity_a_to_b: 3.854540020498121e-09
    periodicity_b_to_a: 4.0464167572196175e-09
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: 0.19999999999999998
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_m0_20_h_p0_10
step_cost:
  total: 4988.426952230772
  torque: 4833.630306138082
  posture: 154.7966460926897
problem_key: 61feed62e34ab25d
