problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.3
  step_height_m: -0.05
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
iterations: 26
solve_time_s: 24.82846375299414
dynamics_time_s: 8.138384063066042
cost:
  total: 4356.458731412865
  torque: 4178.251088855308
  posture: 178.2076425575564
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.6218465345044804e-06
    stance_foot_height_m: 2.7235153211499497e-06
    rod_closure_m: 1.4573608986268027e-10
    friction_cone_N: 3.139873106037649e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4505115208783596e-05
    average_torso_yaw_rad: 2.329088784943506e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.557573115488192e-11
    touchdown_foot_height_m: 3.369596268676389e-12
    impact_velocity_xy_mps: 1.033296712082965e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-14
  worst_violation: 1.4505115208783596e-05
  forward_simulation:
    pelvis_deviation_m: 1.6065066727807212e-05
    swing_foot_deviation_m: 0.00022761445912415786
    forward_sim_deviation_m: 0.00022761445912415786
    integrator_steps: 98
  forward_sim_deviation_m: 0.00022761445912415786
  periodicity_residual: 1.8027289571120875e-06
  dynamics_residual_N: 0.4861393736426223
  pair:
    periodicity_a_to_b: 1.8027289571120875e-06
    periodicity_b_to_a: 2.4830820122279107e-08
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: 0.30000000000000016
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_m0_30_h_m0_05
step_cost:
  total: 4313.310876113719
  torque: 4134.899798438733
  posture: 178.41107767498605
problem_key: c93ed22693289687
