problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.2
  step_height_m: 0.1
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
iterations: 10
solve_time_s: 7.409345970998402
dynamics_time_s: 1.8380872609996004
cost:
  total: 4773.962261551585
  torque: 4624.439407828093
  posture: 149.52285372349124
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.7164235379545376e-06
    stance_foot_height_m: 1.9019622916824352e-06
    rod_closure_m: 2.7594126983387923e-10
    friction_cone_N: 1.422847912292682e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1725223001292544e-05
    average_torso_yaw_rad: 4.993955235617614e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.1607484412911954e-11
    touchdown_foot_height_m: 3.700789674709881e-12
    impact_velocity_xy_mps: 7.477074515094273e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.021405182655144e-14
  worst_violation: 1.1725223001292544e-05
  forward_simulation:
    pelvis_deviation_m: 1.5265604005144742e-05
    swing_foot_deviation_m: 0.00010381218245054168
    forward_sim_deviation_m: 0.00010381218245054168
    integrator_steps: 101
  forward_sim_deviation_m: 0.00010381218245054168
  periodicity_residual: 1.953449046965261e-08
  dynamics_residual_N: 0.609097721498685
  pair:
    periodicity_a_to_b: 1.953449046965261e-08
    periodicity_b_to_a: 1.7202778312963574e-08
    average_sagittal_velocity_mps: 0.6000000000000003
    average_lateral_velocity_mps: -0.19999999999999984
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_20_h_p0_10
step_cost:
  total: 4747.0659573010835
  torque: 4594.179606119748
  posture: 152.88635118133533
problem_key: cf0e5900588927a1
