problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.1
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
iterations: 13
solve_time_s: 6.193188669996744
dynamics_time_s: 1.633585755014792
cost:
  total: 4210.351482789083
  torque: 4076.6735372914954
  posture: 133.67794549758776
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3323356221062177e-07
    stance_foot_height_m: 9.521427969672036e-08
    rod_closure_m: 7.033928994815142e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2836484526225074e-07
    average_torso_yaw_rad: 4.71828110480731e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.774460887775578e-11
    touchdown_foot_height_m: 2.581351798980336e-12
    impact_velocity_xy_mps: 1.36222430904831e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.103828801926284e-15
  worst_violation: 4.71828110480731e-07
  forward_simulation:
    pelvis_deviation_m: 7.628122730094686e-08
    swing_foot_deviation_m: 3.037898916230135e-06
    forward_sim_deviation_m: 3.037898916230135e-06
    integrator_steps: 110
  forward_sim_deviation_m: 3.037898916230135e-06
  periodicity_residual: 4.070687786850158e-09
  dynamics_residual_N: 0.09178158543667969
  pair:
    periodicity_a_to_b: 3.981661000906911e-09
    periodicity_b_to_a: 4.070687786850158e-09
    average_sagittal_velocity_mps: -0.6000000000000001
    average_lateral_velocity_mps: 0.09999999999999981
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.942890293094024e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_m0_10_h_p0_05
step_cost:
  total: 4238.03683613368
  torque: 4102.056717324892
  posture: 135.9801188087881
problem_key: 5a637ee6006a2236
