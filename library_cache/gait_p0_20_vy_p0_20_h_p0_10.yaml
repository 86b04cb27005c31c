problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.2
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
iterations: 10
solve_time_s: 2.379835642001126
dynamics_time_s: 0.5574473349843174
cost:
  total: 4704.260441368269
  torque: 4617.54907410007
  posture: 86.71136726819955
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.219764890433524e-08
    stance_foot_height_m: 7.778116893619735e-08
    rod_closure_m: 1.1027656565687494e-10
    friction_cone_N: 1.0610822333688118e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2755355811754797e-07
    average_torso_yaw_rad: 3.780900431073989e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.714727788088408e-10
    touchdown_foot_height_m: 2.6863095081708366e-11
    impact_velocity_xy_mps: 3.09805780747234e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.8347103270552907e-13
  worst_violation: 3.780900431073989e-07
  forward_simulation:
    pelvis_deviation_m: 1.5736081584849778e-07
    swing_foot_deviation_m: 3.694700012414643e-06
    forward_sim_deviation_m: 3.694700012414643e-06
    integrator_steps: 112
  forward_sim_deviation_m: 3.694700012414643e-06
  periodicity_residual: 4.042927104208616e-09
  dynamics_residual_N: 0.0748874337530765
  pair:
    periodicity_a_to_b: 4.042927104208616e-09
    periodicity_b_to_a: 3.80248810216699e-09
    average_sagittal_velocity_mps: 0.19999999999999837
    average_lateral_velocity_mps: 0.19999999999999976
    average_sagittal_velocity_error_mps: 1.6375789613221059e-15
    average_lateral_velocity_error_mps: 2.498001805406602e-16
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_m0_20_h_p0_10
step_cost:
  total: 4792.955855589248
  torque: 4704.683498605401
  posture: 88.27235698384753
problem_key: de878469a7ca5fb9
