problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.1
  step_height_m: 0.0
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
iterations: 17
solve_time_s: 17.700931357001537
dynamics_time_s: 5.390330281981733
cost:
  total: 3884.6218963817355
  torque: 3749.3724254887325
  posture: 135.24947089300338
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7998813293673699e-06
    stance_foot_height_m: 1.114745930549943e-06
    rod_closure_m: 1.884112865724319e-10
    friction_cone_N: 5.0133499088731175e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.720791592544033e-06
    average_torso_yaw_rad: 4.923642013445872e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.395285900429921e-12
    touchdown_foot_height_m: 1.0604989109097573e-12
    impact_velocity_xy_mps: 1.783347775008437e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.661338147750939e-16
  worst_violation: 9.720791592544033e-06
  forward_simulation:
    pelvis_deviation_m: 1.1476901322890033e-05
    swing_foot_deviation_m: 0.00017134813925470663
    forward_sim_deviation_m: 0.00017134813925470663
    integrator_steps: 101
  forward_sim_deviation_m: 0.00017134813925470663
  periodicity_residual: 9.441665987930392e-08
  dynamics_residual_N: 0.43757206078898214
  pair:
    periodicity_a_to_b: 9.441665987930392e-08
    periodicity_b_to_a: 2.6306651579321993e-08
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: 0.10000000000000002
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_80_vy_m0_10
step_cost:
  total: 3909.9385223431777
  torque: 3773.2435812918075
  posture: 136.69494105137042
problem_key: 5b88df2ff052b1fb
