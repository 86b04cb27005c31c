problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.1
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
iterations: 13
solve_time_s: 3.1214869120012736
dynamics_time_s: 0.7318575920144212
cost:
  total: 4037.958948515058
  torque: 3902.073932846105
  posture: 135.88501566895297
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.027530535408939e-07
    stance_foot_height_m: 2.0275602488628586e-07
    rod_closure_m: 5.7162052868875435e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5286038683719673e-07
    average_torso_yaw_rad: 2.511159413862065e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.957350676408182e-11
    touchdown_foot_height_m: 3.592737218838238e-12
    impact_velocity_xy_mps: 1.2694505169275061e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.957634137601417e-13
  worst_violation: 2.511159413862065e-07
  forward_simulation:
    pelvis_deviation_m: 2.958131512348627e-07
    swing_foot_deviation_m: 1.2708480494860416e-06
    forward_sim_deviation_m: 1.2708480494860416e-06
    integrator_steps: 102
  forward_sim_deviation_m: 1.2708480494860416e-06
  periodicity_residual: 4.3274836769580105e-09
  dynamics_residual_N: 0.18420190374002843
  pair:
    periodicity_a_to_b: 4.172325263063215e-09
    periodicity_b_to_a: 4.3274836769580105e-09
    average_sagittal_velocity_mps: -1.0000000000000002
    average_lateral_velocity_mps: 0.09999999999999991
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 9.71445146547012e-17
initial_guess: warm-primal-dual from one step
partner: gait_m1_00_vy_m0_10
step_cost:
  total: 4055.1748245524614
  torque: 3917.539058724744
  posture: 137.63576582771762
problem_key: 55bc99087c56ea28
