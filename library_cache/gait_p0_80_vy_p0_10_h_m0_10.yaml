problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.1
  step_height_m: -0.1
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
iterations: 10
solve_time_s: 7.452166370996565
dynamics_time_s: 1.9923010560232797
cost:
  total: 4615.829164284054
  torque: 4475.742746360249
  posture: 140.0864179238045
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.375966668757834e-06
    stance_foot_height_m: 1.4235102344523076e-06
    rod_closure_m: 1.5653267571025253e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0232680942909597e-05
    average_torso_yaw_rad: 4.853594855365462e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.8638221404606934e-10
    touchdown_foot_height_m: 1.877030475494479e-11
    impact_velocity_xy_mps: 3.059175135433634e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.623767952376511e-13
  worst_violation: 1.0232680942909597e-05
  forward_simulation:
    pelvis_deviation_m: 5.302123616018317e-06
    swing_foot_deviation_m: 1.8863698725602983e-05
    forward_sim_deviation_m: 1.8863698725602983e-05
    integrator_steps: 102
  forward_sim_deviation_m: 1.8863698725602983e-05
  periodicity_residual: 2.7640955302388193e-08
  dynamics_residual_N: 0.47517600742306954
  pair:
    periodicity_a_to_b: 2.301801771409373e-08
    periodicity_b_to_a: 2.7640955302388193e-08
    average_sagittal_velocity_mps: 0.7999999999999996
    average_lateral_velocity_mps: 0.09999999999999847
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 1.5404344466674047e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_80_vy_m0_10_h_m0_10
step_cost:
  total: 4585.111729931452
  torque: 4447.924007103736
  posture: 137.187722827716
problem_key: 2a86d76768cb7e52
