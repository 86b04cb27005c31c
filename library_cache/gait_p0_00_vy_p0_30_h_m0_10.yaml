problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.3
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
iterations: 10
solve_time_s: 4.80906812199828
dynamics_time_s: 1.1510126080174814
cost:
  total: 4587.787080013924
  torque: 4466.679623389537
  posture: 121.10745662438742
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0172898462501578e-07
    stance_foot_height_m: 6.778747650704187e-08
    rod_closure_m: 6.738221092206231e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.186821502704639e-08
    average_torso_yaw_rad: 2.983185090442561e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2985152016554897e-11
    touchdown_foot_height_m: 1.9173551635276453e-12
    impact_velocity_xy_mps: 1.7865463448896168e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.4210854715202004e-14
  worst_violation: 2.983185090442561e-07
  forward_simulation:
    pelvis_deviation_m: 1.1472900665935088e-07
    swing_foot_deviation_m: 1.2483550087888147e-06
    forward_sim_deviation_m: 1.2483550087888147e-06
    integrator_steps: 112
  forward_sim_deviation_m: 1.2483550087888147e-06
  periodicity_residual: 4.213661281005088e-09
  dynamics_residual_N: 0.03999743591060678
  pair:
    periodicity_a_to_b: 3.983467763979398e-09
    periodicity_b_to_a: 4.213661281005088e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_m0_30_h_m0_10
step_cost:
  total: 4421.360636308202
  torque: 4302.446258515541
  posture: 118.91437779266113
problem_key: fccc9797d572923a
