problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.1
  step_height_m: 0.05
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
solve_time_s: 3.9608010520023527
dynamics_time_s: 1.1297213229481713
cost:
  total: 4631.170108812825
  torque: 4485.551235921665
  posture: 145.61887289116106
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.2734632112164643e-06
    stance_foot_height_m: 1.6732768971725043e-06
    rod_closure_m: 2.2838153590498678e-10
    friction_cone_N: 2.520300754584666e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1286791158676375e-05
    average_torso_yaw_rad: 6.57504694190781e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.726584114824085e-10
    touchdown_foot_height_m: 5.03050170963526e-11
    impact_velocity_xy_mps: 1.4374397765831715e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.7810197761036761e-12
  worst_violation: 1.1286791158676375e-05
  forward_simulation:
    pelvis_deviation_m: 1.1125427594977397e-05
    swing_foot_deviation_m: 6.446874391776914e-05
    forward_sim_deviation_m: 6.446874391776914e-05
    integrator_steps: 102
  forward_sim_deviation_m: 6.446874391776914e-05
  periodicity_residual: 2.523133124654464e-08
  dynamics_residual_N: 0.6502164216480537
  pair:
    periodicity_a_to_b: 2.523133124654464e-08
    periodicity_b_to_a: 2.2275523647863338e-08
    average_sagittal_velocity_mps: 1.0000000000000007
    average_lateral_velocity_mps: -0.10000000000000031
    average_sagittal_velocity_error_mps: 6.661338147750939e-16
    average_lateral_velocity_error_mps: 3.0531133177191805e-16
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_p0_10_h_p0_05
step_cost:
  total: 4620.97645275402
  torque: 4473.607297185037
  posture: 147.369155568983
problem_key: 3a48890345762238
