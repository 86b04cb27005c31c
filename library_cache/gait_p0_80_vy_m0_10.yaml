problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.1
  step_height_m: 0.0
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
solve_time_s: 8.181729417003226
dynamics_time_s: 2.0971187580144033
cost:
  total: 4010.4829401837524
  torque: 3876.5064498342363
  posture: 133.9764903495157
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.374493355813967e-06
    stance_foot_height_m: 1.1462725919217376e-06
    rod_closure_m: 1.2179424135894124e-10
    friction_cone_N: 1.7345284255315293e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.56368155459168e-06
    average_torso_yaw_rad: 5.815933696901206e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0898030361009705e-10
    touchdown_foot_height_m: 1.018785750206419e-11
    impact_velocity_xy_mps: 1.0868639538710867e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.9102054927298013e-13
  worst_violation: 9.56368155459168e-06
  forward_simulation:
    pelvis_deviation_m: 8.62695158202903e-06
    swing_foot_deviation_m: 5.5578825160439484e-05
    forward_sim_deviation_m: 5.5578825160439484e-05
    integrator_steps: 101
  forward_sim_deviation_m: 5.5578825160439484e-05
  periodicity_residual: 2.8125139550638778e-08
  dynamics_residual_N: 0.58038282215729
  pair:
    periodicity_a_to_b: 2.8125139550638778e-08
    periodicity_b_to_a: 2.3412496386043813e-08
    average_sagittal_velocity_mps: 0.8000000000000013
    average_lateral_velocity_mps: -0.09999999999999891
    average_sagittal_velocity_error_mps: 1.2212453270876722e-15
    average_lateral_velocity_error_mps: 1.096345236817342e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_80_vy_p0_10
step_cost:
  total: 4001.636286871417
  torque: 3866.1224425096093
  posture: 135.51384436180757
problem_key: 08443bffa69b581d
