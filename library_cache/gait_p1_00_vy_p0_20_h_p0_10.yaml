problem:
  speed_mps: 1.0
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
iterations: 14
solve_time_s: 3.8568031110044103
dynamics_time_s: 0.9585549879993778
cost:
  total: 5074.086285852043
  torque: 4903.427165781419
  posture: 170.6591200706245
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.530664215723676e-07
    stance_foot_height_m: 1.5306635473000263e-07
    rod_closure_m: 1.9240042892221254e-10
    friction_cone_N: 1.4867352834183924e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1248163167822288e-07
    average_torso_yaw_rad: 5.688806952027989e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.291069770488008e-13
    touchdown_foot_height_m: 1.412203687323199e-13
    impact_velocity_xy_mps: 2.002040937545968e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.353672812205332e-14
  worst_violation: 5.688806952027989e-07
  forward_simulation:
    pelvis_deviation_m: 8.228444725410799e-07
    swing_foot_deviation_m: 1.3526243804896933e-05
    forward_sim_deviation_m: 1.3526243804896933e-05
    integrator_steps: 102
  forward_sim_deviation_m: 1.3526243804896933e-05
  periodicity_residual: 3.744716536857595e-09
  dynamics_residual_N: 0.3123325742447456
  pair:
    periodicity_a_to_b: 3.744716536857595e-09
    periodicity_b_to_a: 3.3491867057477975e-09
    average_sagittal_velocity_mps: 1.0
    average_lateral_velocity_mps: 0.2000000000000001
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_20_h_p0_10
step_cost:
  total: 5097.500982645902
  torque: 4930.114350285946
  posture: 167.38663235995622
problem_key: 7824b6dfb17bbfb3
