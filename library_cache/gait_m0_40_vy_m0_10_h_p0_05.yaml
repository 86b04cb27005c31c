problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.1
  step_height_m: 0.05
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
iterations: 16
solve_time_s: 7.222378197999205
dynamics_time_s: 1.7497604390227934
cost:
  total: 4140.133333103517
  torque: 4026.8990949068047
  posture: 113.23423819671228
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1954068145081376e-07
    stance_foot_height_m: 9.462405444610189e-08
    rod_closure_m: 6.853428935471584e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.533861183993709e-07
    average_torso_yaw_rad: 3.232429586730269e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.975910984776866e-11
    touchdown_foot_height_m: 4.788974772296228e-12
    impact_velocity_xy_mps: 3.0643425297238736e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1723955140041653e-13
  worst_violation: 3.232429586730269e-07
  forward_simulation:
    pelvis_deviation_m: 5.24459305016711e-08
    swing_foot_deviation_m: 8.550792492148551e-07
    forward_sim_deviation_m: 8.550792492148551e-07
    integrator_steps: 107
  forward_sim_deviation_m: 8.550792492148551e-07
  periodicity_residual: 4.0361701758584445e-09
  dynamics_residual_N: 0.06185359565639281
  pair:
    periodicity_a_to_b: 4.0361701758584445e-09
    periodicity_b_to_a: 3.96814947567492e-09
    average_sagittal_velocity_mps: -0.3999999999999991
    average_lateral_velocity_mps: -0.10000000000000162
    average_sagittal_velocity_error_mps: 9.43689570931383e-16
    average_lateral_velocity_error_mps: 1.609823385706477e-15
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_p0_10_h_p0_05
step_cost:
  total: 4105.141722429818
  torque: 3995.285922128434
  posture: 109.85580030138449
problem_key: e21ff9860d59b283
