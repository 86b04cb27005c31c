problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.3
  step_height_m: 0.0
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
iterations: 19
solve_time_s: 8.322773138002958
dynamics_time_s: 2.0107524460327113
cost:
  total: 3858.5783291896723
  torque: 3759.0893611546107
  posture: 99.48896803506156
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0769996953985395e-07
    stance_foot_height_m: 5.747200447492329e-08
    rod_closure_m: 4.463296399137562e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.439890949548855e-07
    average_torso_yaw_rad: 2.681664635994065e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.264789519855994e-12
    touchdown_foot_height_m: 9.297215775028178e-13
    impact_velocity_xy_mps: 8.180437230387305e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-16
  worst_violation: 2.681664635994065e-07
  forward_simulation:
    pelvis_deviation_m: 1.479688793698352e-07
    swing_foot_deviation_m: 1.2679032922841516e-06
    forward_sim_deviation_m: 1.2679032922841516e-06
    integrator_steps: 105
  forward_sim_deviation_m: 1.2679032922841516e-06
  periodicity_residual: 4.168566991591405e-09
  dynamics_residual_N: 0.11927192655357644
  pair:
    periodicity_a_to_b: 4.168566991591405e-09
    periodicity_b_to_a: 3.8462360518742855e-09
    average_sagittal_velocity_mps: -0.4000000000000001
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 5.551115123125783e-17
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_30
step_cost:
  total: 3822.2976376696984
  torque: 3723.013062776639
  posture: 99.28457489305929
problem_key: c81b745b4c31c7d8
