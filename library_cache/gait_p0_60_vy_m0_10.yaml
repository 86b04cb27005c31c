problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.1
  step_height_m: 0.0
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
solve_time_s: 5.3320943450016784
dynamics_time_s: 1.23201128198707
cost:
  total: 3853.9409805348578
  torque: 3721.8592844036043
  posture: 132.08169613125355
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2266259631632526e-07
    stance_foot_height_m: 6.924151090687003e-08
    rod_closure_m: 3.82170961543693e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.454005989377649e-07
    average_torso_yaw_rad: 4.4626384478833186e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.958292240203224e-14
    touchdown_foot_height_m: 5.602740493770852e-13
    impact_velocity_xy_mps: 1.0502862034938998e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.5876189252139739e-13
  worst_violation: 4.4626384478833186e-07
  forward_simulation:
    pelvis_deviation_m: 3.188061133106562e-07
    swing_foot_deviation_m: 3.789341444544111e-06
    forward_sim_deviation_m: 3.789341444544111e-06
    integrator_steps: 105
  forward_sim_deviation_m: 3.789341444544111e-06
  periodicity_residual: 4.372751494230442e-09
  dynamics_residual_N: 0.08860303502310884
  pair:
    periodicity_a_to_b: 4.372751494230442e-09
    periodicity_b_to_a: 4.3621923850878375e-09
    average_sagittal_velocity_mps: 0.5999999999999993
    average_lateral_velocity_mps: -0.09999999999999992
    average_sagittal_velocity_error_mps: 6.661338147750939e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_60_vy_p0_10
step_cost:
  total: 3851.961864403982
  torque: 3718.322858009049
  posture: 133.63900639493272
problem_key: 80fa7deda8d892fc
