problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.1
  step_height_m: -0.1
  step_time_s: 0.4
  num_knots: 18
  refined_end_intervals: 2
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
    cold_start: touchdown_first
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 13
solve_time_s: 5.015204850002192
dynamics_time_s: 1.3344243909741635
cost:
  total: 4376.6967839312
  torque: 4262.104717053501
  posture: 114.59206687769819
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7335306079641066e-06
    stance_foot_height_m: 1.0233679707608023e-06
    rod_closure_m: 1.1676792865955576e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.635474894140603e-06
    average_torso_yaw_rad: 2.8622504796740715e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.0555823480507524e-11
    touchdown_foot_height_m: 3.679404003698039e-12
    impact_velocity_xy_mps: 1.739491606311816e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.5086599464430037e-11
  worst_violation: 9.635474894140603e-06
  forward_simulation:
    pelvis_deviation_m: 4.349744269863555e-06
    swing_foot_deviation_m: 2.8624794447372524e-05
    forward_sim_deviation_m: 2.8624794447372524e-05
    integrator_steps: 102
  forward_sim_deviation_m: 2.8624794447372524e-05
  periodicity_residual: 2.2263633714381115e-08
  dynamics_residual_N: 0.2963593761598773
  pair:
    periodicity_a_to_b: 1.923889625388142e-08
    periodicity_b_to_a: 2.2263633714381115e-08
    average_sagittal_velocity_mps: 0.4000000000000059
    average_lateral_velocity_mps: 0.0999999999999945
    average_sagittal_velocity_error_mps: 5.88418203051333e-15
    average_lateral_velocity_error_mps: 5.509481759702339e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_m0_10_h_m0_10
step_cost:
  total: 4337.384982807701
  torque: 4226.68421524224
  posture: 110.70076756546108
problem_key: 8cd2fc06782be600
