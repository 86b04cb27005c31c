problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.1
  step_height_m: -0.05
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
solve_time_s: 3.5965936289940146
dynamics_time_s: 0.8379169159816229
cost:
  total: 4031.9113152093387
  torque: 3894.759331405485
  posture: 137.1519838038531
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.435249725387222e-07
    stance_foot_height_m: 1.4352869028011472e-07
    rod_closure_m: 5.6336824094671556e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4226508316657178e-07
    average_torso_yaw_rad: 4.524771493228351e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.125567976886485e-11
    touchdown_foot_height_m: 4.59691312792998e-12
    impact_velocity_xy_mps: 1.520416778588718e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.731148640577885e-14
  worst_violation: 4.524771493228351e-07
  forward_simulation:
    pelvis_deviation_m: 6.073785615842338e-08
    swing_foot_deviation_m: 1.6437566386319195e-06
    forward_sim_deviation_m: 1.6437566386319195e-06
    integrator_steps: 102
  forward_sim_deviation_m: 1.6437566386319195e-06
  periodicity_residual: 4.438573480980423e-09
  dynamics_residual_N: 0.07372370501751924
  pair:
    periodicity_a_to_b: 4.295962252598429e-09
    periodicity_b_to_a: 4.438573480980423e-09
    average_sagittal_velocity_mps: -0.6000000000000002
    average_lateral_velocity_mps: 0.09999999999999977
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.3592239273284576e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_m0_10_h_m0_05
step_cost:
  total: 4020.119237028067
  torque: 3882.1383350343904
  posture: 137.98090199367644
problem_key: 1d3764226b8d779a
