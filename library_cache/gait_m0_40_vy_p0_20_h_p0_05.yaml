problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.2
  step_height_m: 0.05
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
iterations: 21
solve_time_s: 16.21374517199729
dynamics_time_s: 5.720397706973017
cost:
  total: 4209.688293476258
  torque: 4111.043669621323
  posture: 98.6446238549349
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.155214558097196e-06
    stance_foot_height_m: 8.694220178448453e-07
    rod_closure_m: 2.45125586495476e-10
    friction_cone_N: 1.0335857388581954e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0360535776787101e-05
    average_torso_yaw_rad: 2.786692614852878e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.082453175769168e-11
    touchdown_foot_height_m: 8.008843588314107e-12
    impact_velocity_xy_mps: 4.827915844884956e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.9333423750822476e-12
  worst_violation: 1.0360535776787101e-05
  forward_simulation:
    pelvis_deviation_m: 1.4501517041697412e-05
    swing_foot_deviation_m: 0.0001488348175363001
    forward_sim_deviation_m: 0.0001488348175363001
    integrator_steps: 100
  forward_sim_deviation_m: 0.0001488348175363001
  periodicity_residual: 3.484154038613241e-07
  dynamics_residual_N: 0.20039739796987277
  pair:
    periodicity_a_to_b: 3.484154038613241e-07
    periodicity_b_to_a: 5.0812031915370426e-08
    average_sagittal_velocity_mps: -0.3999999999999969
    average_lateral_velocity_mps: 0.20000000000000115
    average_sagittal_velocity_error_mps: 3.1086244689504383e-15
    average_lateral_velocity_error_mps: 1.1379786002407855e-15
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_m0_20_h_p0_05
step_cost:
  total: 4279.277221651854
  torque: 4177.5804163809835
  posture: 101.69680527087077
problem_key: 33628819cd6a76a8
