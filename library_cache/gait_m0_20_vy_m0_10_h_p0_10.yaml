problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.1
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
iterations: 12
solve_time_s: 6.685120604997792
dynamics_time_s: 2.0231952439498855
cost:
  total: 4594.472826682233
  torque: 4515.813363587693
  posture: 78.65946309454019
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.3420921453780617e-06
    stance_foot_height_m: 1.3565133239606952e-06
    rod_closure_m: 2.7760249654562585e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1161452383356507e-05
    average_torso_yaw_rad: 3.5623255927975733e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.520048023117291e-12
    touchdown_foot_height_m: 1.2671530491559224e-12
    impact_velocity_xy_mps: 5.586864304518713e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.9384494009955233e-13
  worst_violation: 1.1161452383356507e-05
  forward_simulation:
    pelvis_deviation_m: 2.0340417315963092e-05
    swing_foot_deviation_m: 0.000165585882994206
    forward_sim_deviation_m: 0.000165585882994206
    integrator_steps: 101
  forward_sim_deviation_m: 0.000165585882994206
  periodicity_residual: 2.6309223266629544e-07
  dynamics_residual_N: 0.23434340319402125
  pair:
    periodicity_a_to_b: 2.1766685787127926e-08
    periodicity_b_to_a: 2.6309223266629544e-07
    average_sagittal_velocity_mps: -0.20000000000000115
    average_lateral_velocity_mps: -0.09999999999999634
    average_sagittal_velocity_error_mps: 1.1379786002407855e-15
    average_lateral_velocity_error_mps: 3.6637359812630166e-15
initial_guess: warm-primal-dual from one step
partner: gait_m0_20_vy_p0_10_h_p0_10
step_cost:
  total: 4560.356120752043
  torque: 4481.917034206422
  posture: 78.43908654562124
problem_key: 92e49013030f1028
