problem:
  speed_mps: 0.4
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
iterations: 16
solve_time_s: 4.753639441994892
dynamics_time_s: 1.1098088870130596
cost:
  total: 4070.3650045196614
  torque: 3956.234372839946
  posture: 114.13063167971526
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1719335805959741e-07
    stance_foot_height_m: 8.660641503260846e-08
    rod_closure_m: 5.0277892960082227e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.577125221361857e-07
    average_torso_yaw_rad: 2.5550496701026715e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.7518664408525378e-12
    touchdown_foot_height_m: 2.8162194798397877e-13
    impact_velocity_xy_mps: 8.466449763488981e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.55262477821816e-12
  worst_violation: 2.5550496701026715e-07
  forward_simulation:
    pelvis_deviation_m: 1.697340557974344e-07
    swing_foot_deviation_m: 1.084040069988761e-06
    forward_sim_deviation_m: 1.084040069988761e-06
    integrator_steps: 107
  forward_sim_deviation_m: 1.084040069988761e-06
  periodicity_residual: 4.4516368369329484e-09
  dynamics_residual_N: 0.061824596701990586
  pair:
    periodicity_a_to_b: 4.412109899654126e-09
    periodicity_b_to_a: 4.4516368369329484e-09
    average_sagittal_velocity_mps: 0.40000000000000535
    average_lateral_velocity_mps: 0.09999999999999803
    average_sagittal_velocity_error_mps: 5.329070518200751e-15
    average_lateral_velocity_error_mps: 1.970645868709653e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_m0_10_h_m0_05
step_cost:
  total: 4033.309163318765
  torque: 3922.300726476794
  posture: 111.00843684197098
problem_key: 0a921961f798cfa1
