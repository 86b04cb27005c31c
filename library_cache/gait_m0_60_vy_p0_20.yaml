problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.2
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
iterations: 18
solve_time_s: 17.95732776600198
dynamics_time_s: 6.109950776008191
cost:
  total: 3800.5913387530863
  torque: 3657.8061910627252
  posture: 142.7851476903611
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7339615814709886e-06
    stance_foot_height_m: 6.485443709500216e-07
    rod_closure_m: 1.8071011353981703e-10
    friction_cone_N: 1.6828212717939883e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0148208225280065e-05
    average_torso_yaw_rad: 4.361233559891948e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.4000149407661975e-11
    touchdown_foot_height_m: 3.3257424592036955e-12
    impact_velocity_xy_mps: 1.5307533018926733e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.878808302853031e-12
  worst_violation: 1.0148208225280065e-05
  forward_simulation:
    pelvis_deviation_m: 1.0544359632105042e-05
    swing_foot_deviation_m: 0.00013904913084180346
    forward_sim_deviation_m: 0.00013904913084180346
    integrator_steps: 101
  forward_sim_deviation_m: 0.00013904913084180346
  periodicity_residual: 4.21852923482291e-07
  dynamics_residual_N: 0.2898233121157876
  pair:
    periodicity_a_to_b: 4.21852923482291e-07
    periodicity_b_to_a: 2.5603884123981402e-08
    average_sagittal_velocity_mps: -0.5999999999999985
    average_lateral_velocity_mps: 0.19999999999999957
    average_sagittal_velocity_error_mps: 1.4432899320127035e-15
    average_lateral_velocity_error_mps: 4.440892098500626e-16
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_20
step_cost:
  total: 3840.620341399637
  torque: 3695.443410707504
  posture: 145.17693069213297
problem_key: 9b2c445fbbecd72d
