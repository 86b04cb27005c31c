problem:
  speed_mps: -0.6
  lateral_speed_mps: -0.3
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
iterations: 26
solve_time_s: 14.686293400001887
dynamics_time_s: 4.149507966016245
cost:
  total: 4400.608395156435
  torque: 4228.7879861782385
  posture: 171.82040897819707
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.29469935099469e-06
    stance_foot_height_m: 1.944741379822368e-06
    rod_closure_m: 2.0969492808831092e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4104394378026568e-05
    average_torso_yaw_rad: 3.2845716897299433e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.6027036593055642e-11
    touchdown_foot_height_m: 3.589503694279017e-12
    impact_velocity_xy_mps: 4.1662229222083624e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.966338534335591e-13
  worst_violation: 1.4104394378026568e-05
  forward_simulation:
    pelvis_deviation_m: 9.017549012524958e-06
    swing_foot_deviation_m: 7.912271327008677e-05
    forward_sim_deviation_m: 7.912271327008677e-05
    integrator_steps: 101
  forward_sim_deviation_m: 7.912271327008677e-05
  periodicity_residual: 7.287742841421974e-07
  dynamics_residual_N: 0.29651385124406104
  pair:
    periodicity_a_to_b: 2.7353488918357982e-08
    periodicity_b_to_a: 7.287742841421974e-07
    average_sagittal_velocity_mps: -0.6000000000000031
    average_lateral_velocity_mps: -0.29999999999999905
    average_sagittal_velocity_error_mps: 3.1086244689504383e-15
    average_lateral_velocity_error_mps: 9.43689570931383e-16
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_p0_30_h_m0_10
step_cost:
  total: 4454.895864323249
  torque: 4282.531756317639
  posture: 172.36410800561066
problem_key: fe4f3a49cf4bc6fe
