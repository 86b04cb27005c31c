problem:
  speed_mps: 0.8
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
iterations: 31
solve_time_s: 8.430858859996079
dynamics_time_s: 2.2396059300299385
cost:
  total: 4896.032396006645
  torque: 4731.600912056728
  posture: 164.43148394991675
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.4429612149591264e-07
    stance_foot_height_m: 1.2887130937389024e-07
    rod_closure_m: 2.0874468820153425e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.13862632600581e-07
    average_torso_yaw_rad: 4.958849272049606e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.02609547446528e-11
    touchdown_foot_height_m: 1.1038531200213697e-12
    impact_velocity_xy_mps: 2.1181159257088744e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.731148640577885e-14
  worst_violation: 4.958849272049606e-07
  forward_simulation:
    pelvis_deviation_m: 8.256191565475152e-07
    swing_foot_deviation_m: 1.0030663278813494e-05
    forward_sim_deviation_m: 1.0030663278813494e-05
    integrator_steps: 102
  forward_sim_deviation_m: 1.0030663278813494e-05
  periodicity_residual: 3.796439607128832e-09
  dynamics_residual_N: 0.1945858031809511
  pair:
    periodicity_a_to_b: 3.796439607128832e-09
    periodicity_b_to_a: 3.4154870043323626e-09
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: 0.2000000000000001
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_m0_20_h_p0_10
step_cost:
  total: 4917.077801891524
  torque: 4756.371719793549
  posture: 160.7060820979748
problem_key: 2809beec3762f167
