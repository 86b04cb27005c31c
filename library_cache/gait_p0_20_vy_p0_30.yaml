problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.3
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
iterations: 11
solve_time_s: 7.029135949000192
dynamics_time_s: 1.9929207829627558
cost:
  total: 3992.5656132427557
  torque: 3892.3419813461956
  posture: 100.22363189655988
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.145963906048266e-06
    stance_foot_height_m: 4.300622569175516e-07
    rod_closure_m: 1.1432210733630654e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.880665069862424e-06
    average_torso_yaw_rad: 2.7788133712960354e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.34578968221978e-11
    touchdown_foot_height_m: 4.5438583451407055e-12
    impact_velocity_xy_mps: 3.3208720278884996e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.871613974913089e-12
  worst_violation: 7.880665069862424e-06
  forward_simulation:
    pelvis_deviation_m: 9.881953594176202e-06
    swing_foot_deviation_m: 6.883199906866629e-05
    forward_sim_deviation_m: 6.883199906866629e-05
    integrator_steps: 100
  forward_sim_deviation_m: 6.883199906866629e-05
  periodicity_residual: 3.490795430494131e-08
  dynamics_residual_N: 0.27173457364789044
  pair:
    periodicity_a_to_b: 1.448392661362874e-08
    periodicity_b_to_a: 3.490795430494131e-08
    average_sagittal_velocity_mps: 0.20000000000000037
    average_lateral_velocity_mps: 0.30000000000000016
    average_sagittal_velocity_error_mps: 3.608224830031759e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_m0_30
step_cost:
  total: 3999.1634145971593
  torque: 3899.0141273793206
  posture: 100.14928721783852
problem_key: 93cc424886e36e19
