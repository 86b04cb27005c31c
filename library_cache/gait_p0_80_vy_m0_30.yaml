problem:
  speed_mps: 0.8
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
iterations: 17
solve_time_s: 4.113581386001897
dynamics_time_s: 1.019738839000638
cost:
  total: 4082.583776873721
  torque: 3911.5295417912694
  posture: 171.0542350824517
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6894877316597778e-07
    stance_foot_height_m: 1.1874667929512306e-07
    rod_closure_m: 5.427736038399189e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2795801177816345e-07
    average_torso_yaw_rad: 4.776424273266432e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.554954417757868e-13
    touchdown_foot_height_m: 7.095157794623219e-13
    impact_velocity_xy_mps: 7.82356818218588e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.661338147750939e-16
  worst_violation: 4.776424273266432e-07
  forward_simulation:
    pelvis_deviation_m: 3.285592313318754e-07
    swing_foot_deviation_m: 4.184353686296949e-06
    forward_sim_deviation_m: 4.184353686296949e-06
    integrator_steps: 107
  forward_sim_deviation_m: 4.184353686296949e-06
  periodicity_residual: 4.32901225977389e-09
  dynamics_residual_N: 0.13146543315246717
  pair:
    periodicity_a_to_b: 4.327813662996505e-09
    periodicity_b_to_a: 4.32901225977389e-09
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_p0_30
step_cost:
  total: 4045.492419368052
  torque: 3871.1876440677925
  posture: 174.30477530025993
problem_key: ca0a6d7e7ecba66a
