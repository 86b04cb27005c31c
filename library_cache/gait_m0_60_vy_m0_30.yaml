problem:
  speed_mps: -0.6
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
iterations: 15
solve_time_s: 6.219485920999432
dynamics_time_s: 1.4992218140032492
cost:
  total: 3846.88556810484
  torque: 3682.997126382481
  posture: 163.8884417223594
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.9536197755354312e-07
    stance_foot_height_m: 1.2469153001792854e-07
    rod_closure_m: 9.831468972265611e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.2072728420978175e-07
    average_torso_yaw_rad: 3.6273049536890076e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.182572397355912e-12
    touchdown_foot_height_m: 9.98000293517265e-13
    impact_velocity_xy_mps: 7.0543675068091005e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.9968028886505635e-15
  worst_violation: 3.6273049536890076e-07
  forward_simulation:
    pelvis_deviation_m: 1.1457021325231407e-07
    swing_foot_deviation_m: 1.3002030963751638e-05
    forward_sim_deviation_m: 1.3002030963751638e-05
    integrator_steps: 100
  forward_sim_deviation_m: 1.3002030963751638e-05
  periodicity_residual: 4.265969522077029e-09
  dynamics_residual_N: 0.28363945986496475
  pair:
    periodicity_a_to_b: 4.265969522077029e-09
    periodicity_b_to_a: 3.921096836112525e-09
    average_sagittal_velocity_mps: -0.5999999999999998
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_p0_30
step_cost:
  total: 3782.3197579828884
  torque: 3623.313341007421
  posture: 159.00641697546735
problem_key: dd5ba3b6d62fba5e
