problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.1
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
solve_time_s: 7.1597114780015545
dynamics_time_s: 2.22033284400095
cost:
  total: 4594.472826679187
  torque: 4515.8133635886115
  posture: 78.6594630905756
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.066561969091274e-06
    stance_foot_height_m: 1.3246963021101843e-06
    rod_closure_m: 3.098215017871553e-10
    friction_cone_N: 2.486303551077879e-06
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2738151041704133e-05
    average_torso_yaw_rad: 3.5386484830665947e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0975928223824558e-10
    touchdown_foot_height_m: 9.730632966054031e-12
    impact_velocity_xy_mps: 4.320173179698378e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.8141044222375058e-13
  worst_violation: 1.2738151041704133e-05
  forward_simulation:
    pelvis_deviation_m: 2.018762447957211e-05
    swing_foot_deviation_m: 0.00017378302734166615
    forward_sim_deviation_m: 0.00017378302734166615
    integrator_steps: 102
  forward_sim_deviation_m: 0.00017378302734166615
  periodicity_residual: 2.6309220624298746e-07
  dynamics_residual_N: 0.2377263312201361
  pair:
    periodicity_a_to_b: 2.6309220624298746e-07
    periodicity_b_to_a: 2.1766684010771087e-08
    average_sagittal_velocity_mps: -0.20000000000000115
    average_lateral_velocity_mps: 0.09999999999999636
    average_sagittal_velocity_error_mps: 1.1379786002407855e-15
    average_lateral_velocity_error_mps: 3.649858193455202e-15
initial_guess: warm-primal-dual from one step
partner: gait_m0_20_vy_m0_10_h_p0_10
step_cost:
  total: 4628.589532523851
  torque: 4549.7096928834835
  posture: 78.87983964036677
problem_key: bc70d9c18fd31f45
