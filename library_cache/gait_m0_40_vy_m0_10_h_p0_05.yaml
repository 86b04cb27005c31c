problem:
  speed_mps: -0.4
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
iterations: 16
solve_time_s: 8.81733162800083
dynamics_time_s: 2.573605911959021
cost:
  total: 4150.785373460766
  torque: 4039.086598529484
  posture: 111.69877493128175
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.1756213950119285e-06
    stance_foot_height_m: 7.858822946571475e-07
    rod_closure_m: 2.2094659435367703e-10
    friction_cone_N: 2.4087467955387807e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0767023705778751e-05
    average_torso_yaw_rad: 3.1213570695905017e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.58308420054802e-11
    touchdown_foot_height_m: 1.0079159729059484e-11
    impact_velocity_xy_mps: 5.233824484918159e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.43911615536308e-13
  worst_violation: 1.0767023705778751e-05
  forward_simulation:
    pelvis_deviation_m: 1.6429873956363304e-05
    swing_foot_deviation_m: 0.00014049590040943045
    forward_sim_deviation_m: 0.00014049590040943045
    integrator_steps: 100
  forward_sim_deviation_m: 0.00014049590040943045
  periodicity_residual: 6.610075586888087e-08
  dynamics_residual_N: 0.24356758531466838
  pair:
    periodicity_a_to_b: 6.610075586888087e-08
    periodicity_b_to_a: 4.0411280766150526e-08
    average_sagittal_velocity_mps: -0.39999999999999536
    average_lateral_velocity_mps: -0.10000000000000259
    average_sagittal_velocity_error_mps: 4.6629367034256575e-15
    average_lateral_velocity_error_mps: 2.581268532253489e-15
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_p0_10_h_p0_05
step_cost:
  total: 4116.7997232913785
  torque: 4008.7450077805943
  posture: 108.05471551078408
problem_key: 1903517e4fad6522
