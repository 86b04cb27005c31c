problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.3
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
iterations: 16
solve_time_s: 8.198313418994076
dynamics_time_s: 2.3438247660305933
cost:
  total: 4737.020402705055
  torque: 4625.5825368804835
  posture: 111.43786582457092
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.298604479686328e-06
    stance_foot_height_m: 1.630470915454929e-06
    rod_closure_m: 3.63388541479992e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4083549378714879e-05
    average_torso_yaw_rad: 3.1216495450690166e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.1769818046550735e-12
    touchdown_foot_height_m: 3.19300141882195e-13
    impact_velocity_xy_mps: 2.170041923932331e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1102230246251565e-14
  worst_violation: 1.4083549378714879e-05
  forward_simulation:
    pelvis_deviation_m: 2.026706499501416e-05
    swing_foot_deviation_m: 0.000204497758153277
    forward_sim_deviation_m: 0.000204497758153277
    integrator_steps: 102
  forward_sim_deviation_m: 0.000204497758153277
  periodicity_residual: 3.67285364344383e-08
  dynamics_residual_N: 0.20824022266550912
  pair:
    periodicity_a_to_b: 2.678439048331427e-08
    periodicity_b_to_a: 3.67285364344383e-08
    average_sagittal_velocity_mps: -0.400000000000001
    average_lateral_velocity_mps: 0.29999999999999954
    average_sagittal_velocity_error_mps: 9.992007221626409e-16
    average_lateral_velocity_error_mps: 4.440892098500626e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_m0_30_h_p0_10
step_cost:
  total: 4864.3866587179855
  torque: 4749.450358648815
  posture: 114.93630006917
problem_key: 33b4e8c0555904c4
