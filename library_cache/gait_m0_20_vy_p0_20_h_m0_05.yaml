problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.2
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
solve_time_s: 4.605732151001575
dynamics_time_s: 1.0921234009874752
cost:
  total: 4108.860473735144
  torque: 4028.427243251456
  posture: 80.43323048368867
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.781638143913085e-08
    stance_foot_height_m: 5.439705338949885e-08
    rod_closure_m: 4.299294253939934e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 5.8120164601844464e-08
    average_torso_yaw_rad: 2.862999190477781e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.5160865582680328e-10
    touchdown_foot_height_m: 1.4468898301700506e-11
    impact_velocity_xy_mps: 1.573641022177552e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.765254609153999e-13
  worst_violation: 2.862999190477781e-07
  forward_simulation:
    pelvis_deviation_m: 1.1900598915818797e-07
    swing_foot_deviation_m: 1.4684317938310958e-06
    forward_sim_deviation_m: 1.4684317938310958e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.4684317938310958e-06
  periodicity_residual: 4.2526925175812025e-09
  dynamics_residual_N: 0.031975348698845885
  pair:
    periodicity_a_to_b: 4.0620588871720376e-09
    periodicity_b_to_a: 4.2526925175812025e-09
    average_sagittal_velocity_mps: -0.2000000000000001
    average_lateral_velocity_mps: 0.20000000000000007
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_20_h_m0_05
step_cost:
  total: 4024.9306955222914
  torque: 3946.445721405592
  posture: 78.48497411669948
problem_key: 6b633cc0bf6b482b
