problem:
  speed_mps: -0.8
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
iterations: 14
solve_time_s: 6.764891880004143
dynamics_time_s: 1.5896911720192293
cost:
  total: 3878.04006632638
  torque: 3742.298489482146
  posture: 135.74157684423406
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6631436036695924e-07
    stance_foot_height_m: 1.407571487282988e-07
    rod_closure_m: 4.809652676129872e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3848488348919084e-07
    average_torso_yaw_rad: 4.688186141274357e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.1778827000918093e-11
    touchdown_foot_height_m: 2.8440028110310323e-12
    impact_velocity_xy_mps: 1.1790738524419808e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.199040866595169e-14
  worst_violation: 4.688186141274357e-07
  forward_simulation:
    pelvis_deviation_m: 2.2927321352560408e-07
    swing_foot_deviation_m: 2.7521347217596098e-06
    forward_sim_deviation_m: 2.7521347217596098e-06
    integrator_steps: 101
  forward_sim_deviation_m: 2.7521347217596098e-06
  periodicity_residual: 4.286338839420978e-09
  dynamics_residual_N: 0.08557258726837169
  pair:
    periodicity_a_to_b: 4.150620319665066e-09
    periodicity_b_to_a: 4.286338839420978e-09
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: 0.10000000000000005
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 4.163336342344337e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_80_vy_m0_10
step_cost:
  total: 3903.438332696244
  torque: 3766.086509218583
  posture: 137.3518234776606
problem_key: 7bea901fab0620ef
