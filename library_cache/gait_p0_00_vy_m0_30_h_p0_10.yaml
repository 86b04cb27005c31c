problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.3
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
iterations: 10
solve_time_s: 2.363612002998707
dynamics_time_s: 0.5517877490419778
cost:
  total: 4848.669242931825
  torque: 4728.26650773489
  posture: 120.40273519693524
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.138451895733922e-08
    stance_foot_height_m: 7.27936526473405e-08
    rod_closure_m: 1.0151357532350858e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 4.4138070883287754e-08
    average_torso_yaw_rad: 3.8970600900096217e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.181464003863561e-10
    touchdown_foot_height_m: 2.0345225504314612e-11
    impact_velocity_xy_mps: 1.6241596012978726e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.3322676295501878e-15
  worst_violation: 3.8970600900096217e-07
  forward_simulation:
    pelvis_deviation_m: 1.4070360727961682e-07
    swing_foot_deviation_m: 3.006326745044811e-06
    forward_sim_deviation_m: 3.006326745044811e-06
    integrator_steps: 115
  forward_sim_deviation_m: 3.006326745044811e-06
  periodicity_residual: 4.109538820351588e-09
  dynamics_residual_N: 0.08106027369757385
  pair:
    periodicity_a_to_b: 3.757002486892702e-09
    periodicity_b_to_a: 4.109538820351588e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_p0_30_h_p0_10
step_cost:
  total: 4667.393279916862
  torque: 4548.784301600479
  posture: 118.6089783163838
problem_key: 8f72cbc33ec0f8e8
