problem:
  speed_mps: -0.4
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
iterations: 17
solve_time_s: 4.917230118000589
dynamics_time_s: 1.0910314030115842
cost:
  total: 4258.3167140339665
  torque: 4141.114654920035
  posture: 117.20205911393099
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3686189537231996e-07
    stance_foot_height_m: 1.0704195162886121e-07
    rod_closure_m: 6.971978550041058e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5844660629247208e-07
    average_torso_yaw_rad: 2.85404072448937e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.0004491211412384e-11
    touchdown_foot_height_m: 4.120315200140112e-12
    impact_velocity_xy_mps: 2.954089750595301e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.691625114603085e-13
  worst_violation: 2.85404072448937e-07
  forward_simulation:
    pelvis_deviation_m: 1.2355352504416792e-07
    swing_foot_deviation_m: 1.4389556986578822e-06
    forward_sim_deviation_m: 1.4389556986578822e-06
    integrator_steps: 101
  forward_sim_deviation_m: 1.4389556986578822e-06
  periodicity_residual: 4.189504021478996e-09
  dynamics_residual_N: 0.07269013731940888
  pair:
    periodicity_a_to_b: 4.189504021478996e-09
    periodicity_b_to_a: 4.066040837358287e-09
    average_sagittal_velocity_mps: -0.40000000000000185
    average_lateral_velocity_mps: -0.09999999999999971
    average_sagittal_velocity_error_mps: 1.8318679906315083e-15
    average_lateral_velocity_error_mps: 2.914335439641036e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_p0_10_h_m0_10
step_cost:
  total: 4273.070527684167
  torque: 4157.082301170071
  posture: 115.9882265140955
problem_key: b01fe1cacc271e18
