problem:
  speed_mps: -0.6
  lateral_speed_mps: -0.1
  step_height_m: -0.1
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
solve_time_s: 3.5902448010019725
dynamics_time_s: 0.8348025929954019
cost:
  total: 4305.322931151757
  torque: 4161.442548806991
  posture: 143.88038234476682
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3796058236786868e-07
    stance_foot_height_m: 1.37961717071311e-07
    rod_closure_m: 6.67030874978991e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1311100734148224e-07
    average_torso_yaw_rad: 4.232530485955791e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2694885005780034e-11
    touchdown_foot_height_m: 1.6853185513809876e-12
    impact_velocity_xy_mps: 1.8098217369200142e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1479706074624119e-13
  worst_violation: 4.232530485955791e-07
  forward_simulation:
    pelvis_deviation_m: 2.6664622881950914e-07
    swing_foot_deviation_m: 3.6954605026250892e-06
    forward_sim_deviation_m: 3.6954605026250892e-06
    integrator_steps: 99
  forward_sim_deviation_m: 3.6954605026250892e-06
  periodicity_residual: 4.192172164962926e-09
  dynamics_residual_N: 0.1803718701508341
  pair:
    periodicity_a_to_b: 4.192172164962926e-09
    periodicity_b_to_a: 4.05525124591577e-09
    average_sagittal_velocity_mps: -0.6000000000000003
    average_lateral_velocity_mps: -0.09999999999999958
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 4.3021142204224816e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_p0_10_h_m0_10
step_cost:
  total: 4316.607790838388
  torque: 4173.617481779152
  posture: 142.99030905923624
problem_key: 0bbd58599c692dac
