problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.3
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
iterations: 14
solve_time_s: 3.9483384109989856
dynamics_time_s: 0.9181051780542475
cost:
  total: 4267.587845578833
  torque: 4090.8852472246454
  posture: 176.70259835418761
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6723470729063106e-07
    stance_foot_height_m: 1.6723461978424004e-07
    rod_closure_m: 6.936617946706747e-11
    friction_cone_N: 5.953406183889176e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 8.248726131032669e-07
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.089474611813407e-07
    average_torso_yaw_rad: 5.53594473773518e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.74087401005798e-11
    touchdown_foot_height_m: 2.0732929262301525e-12
    impact_velocity_xy_mps: 1.4458800476346845e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.7111646261346323e-13
  worst_violation: 8.248726131032669e-07
  forward_simulation:
    pelvis_deviation_m: 6.253404126954993e-07
    swing_foot_deviation_m: 5.804572739509797e-06
    forward_sim_deviation_m: 5.804572739509797e-06
    integrator_steps: 96
  forward_sim_deviation_m: 5.804572739509797e-06
  periodicity_residual: 4.557236366053985e-09
  dynamics_residual_N: 0.1946227636937916
  pair:
    periodicity_a_to_b: 4.557236366053985e-09
    periodicity_b_to_a: 4.468172942750925e-09
    average_sagittal_velocity_mps: 1.0000000000000004
    average_lateral_velocity_mps: 0.29999999999999977
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 2.220446049250313e-16
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_30
step_cost:
  total: 4301.321464414431
  torque: 4127.560910850162
  posture: 173.76055356426917
problem_key: b99f65b7d0fa7ef2
