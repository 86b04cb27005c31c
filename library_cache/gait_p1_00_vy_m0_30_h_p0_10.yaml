problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.3
  step_height_m: 0.1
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
solve_time_s: 4.535600703995442
dynamics_time_s: 1.1279772970228805
cost:
  total: 5125.9243971469
  torque: 4931.252698459839
  posture: 194.67169868706168
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2373945360022454e-07
    stance_foot_height_m: 1.1999309958155013e-07
    rod_closure_m: 1.4753398502875825e-10
    friction_cone_N: 6.059450167510155e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4043700592055132e-07
    average_torso_yaw_rad: 5.526887958580418e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.653003965096971e-13
    touchdown_foot_height_m: 7.170791738175808e-13
    impact_velocity_xy_mps: 2.1560999513559054e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.329070518200751e-15
  worst_violation: 5.526887958580418e-07
  forward_simulation:
    pelvis_deviation_m: 4.905140543483976e-07
    swing_foot_deviation_m: 7.910413849286218e-06
    forward_sim_deviation_m: 7.910413849286218e-06
    integrator_steps: 106
  forward_sim_deviation_m: 7.910413849286218e-06
  periodicity_residual: 3.6972145345259833e-09
  dynamics_residual_N: 0.14652861962827046
  pair:
    periodicity_a_to_b: 3.272461857051212e-09
    periodicity_b_to_a: 3.6972145345259833e-09
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: -0.3000000000000001
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_30_h_p0_10
step_cost:
  total: 5082.759366407259
  torque: 4884.218388811649
  posture: 198.54097759561026
problem_key: 07d3bff14e6534d0
