problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.1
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
solve_time_s: 3.6739130770001793
dynamics_time_s: 0.8748869120245217
cost:
  total: 4353.436923070278
  torque: 4274.292025110264
  posture: 79.14489796001422
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0340225811700243e-07
    stance_foot_height_m: 8.291888671518866e-08
    rod_closure_m: 6.531564178402505e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0068458566856523e-07
    average_torso_yaw_rad: 2.108875338032866e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0621958425542477e-11
    touchdown_foot_height_m: 3.177597074355276e-12
    impact_velocity_xy_mps: 1.8881769845574548e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.684341886080802e-14
  worst_violation: 2.108875338032866e-07
  forward_simulation:
    pelvis_deviation_m: 1.1037756377014786e-07
    swing_foot_deviation_m: 1.5772954940386328e-06
    forward_sim_deviation_m: 1.5772954940386328e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.5772954940386328e-06
  periodicity_residual: 4.3361780277528794e-09
  dynamics_residual_N: 0.04772018554336732
  pair:
    periodicity_a_to_b: 4.281476007061968e-09
    periodicity_b_to_a: 4.3361780277528794e-09
    average_sagittal_velocity_mps: 0.20000000000000032
    average_lateral_velocity_mps: 0.09999999999999984
    average_sagittal_velocity_error_mps: 3.0531133177191805e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_20_vy_m0_10_h_m0_10
step_cost:
  total: 4320.311062294294
  torque: 4241.8616013102965
  posture: 78.44946098399782
problem_key: ba53aee1b55a2219
