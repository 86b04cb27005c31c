problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.1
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
iterations: 17
solve_time_s: 4.620683393004583
dynamics_time_s: 1.0688154250528896
cost:
  total: 3762.519452213529
  torque: 3629.5005938767054
  posture: 133.01885833682354
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.4347507287792993e-07
    stance_foot_height_m: 7.758170419286392e-08
    rod_closure_m: 3.780131763164718e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2499735622002166e-07
    average_torso_yaw_rad: 4.6223207073340863e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.48193102837385e-13
    touchdown_foot_height_m: 3.428229922164405e-13
    impact_velocity_xy_mps: 6.982677457079145e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.3092638912203256e-14
  worst_violation: 4.6223207073340863e-07
  forward_simulation:
    pelvis_deviation_m: 7.247350743289453e-08
    swing_foot_deviation_m: 2.175015933403517e-06
    forward_sim_deviation_m: 2.175015933403517e-06
    integrator_steps: 104
  forward_sim_deviation_m: 2.175015933403517e-06
  periodicity_residual: 4.082761129176049e-09
  dynamics_residual_N: 0.08852881278068914
  pair:
    periodicity_a_to_b: 3.967404238469641e-09
    periodicity_b_to_a: 4.082761129176049e-09
    average_sagittal_velocity_mps: -0.6
    average_lateral_velocity_mps: 0.10000000000000002
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_m0_10
step_cost:
  total: 3784.313756659411
  torque: 3649.7456671525156
  posture: 134.56808950689523
problem_key: 37d9b43f6a5a90d0
