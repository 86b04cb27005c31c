problem:
  speed_mps: -0.6
  lateral_speed_mps: -0.2
  step_height_m: -0.1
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
iterations: 15
solve_time_s: 4.145591553999111
dynamics_time_s: 1.0502652590803336
cost:
  total: 4338.847608144697
  torque: 4182.6846305225845
  posture: 156.162977622112
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6035039283879282e-07
    stance_foot_height_m: 1.3766955020422245e-07
    rod_closure_m: 8.637723869497904e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1914520272536086e-07
    average_torso_yaw_rad: 3.7923944572150134e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.150551255951715e-12
    touchdown_foot_height_m: 5.187739127165969e-12
    impact_velocity_xy_mps: 1.4751178056826575e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2314593789142236e-12
  worst_violation: 3.7923944572150134e-07
  forward_simulation:
    pelvis_deviation_m: 1.4343433520260132e-07
    swing_foot_deviation_m: 7.99142978045108e-06
    forward_sim_deviation_m: 7.99142978045108e-06
    integrator_steps: 100
  forward_sim_deviation_m: 7.99142978045108e-06
  periodicity_residual: 4.070084103080518e-09
  dynamics_residual_N: 0.23484603686447159
  pair:
    periodicity_a_to_b: 4.070084103080518e-09
    periodicity_b_to_a: 3.85144671710691e-09
    average_sagittal_velocity_mps: -0.6000000000000008
    average_lateral_velocity_mps: -0.19999999999999796
    average_sagittal_velocity_error_mps: 7.771561172376096e-16
    average_lateral_velocity_error_mps: 2.0539125955565396e-15
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_p0_20_h_m0_10
step_cost:
  total: 4365.271238702025
  torque: 4210.676355400072
  posture: 154.5948833019527
problem_key: da8aaf9f625542ae
