problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.3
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
iterations: 19
solve_time_s: 4.675909232006234
dynamics_time_s: 1.1734337269808748
cost:
  total: 5125.924396960647
  torque: 4931.252697603417
  posture: 194.67169935723
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5704054556753277e-07
    stance_foot_height_m: 1.5704052166998217e-07
    rod_closure_m: 2.2578783287485749e-10
    friction_cone_N: 3.392060049169357e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.069757400773676e-07
    average_torso_yaw_rad: 5.534441301926173e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.5054418431634651e-13
    touchdown_foot_height_m: 2.5618396293225487e-14
    impact_velocity_xy_mps: 2.1871325714059586e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0169642905566434e-13
  worst_violation: 5.534441301926173e-07
  forward_simulation:
    pelvis_deviation_m: 1.0863680983963422e-06
    swing_foot_deviation_m: 1.3993515581413842e-05
    forward_sim_deviation_m: 1.3993515581413842e-05
    integrator_steps: 103
  forward_sim_deviation_m: 1.3993515581413842e-05
  periodicity_residual: 3.6968343941623516e-09
  dynamics_residual_N: 0.3265900613215571
  pair:
    periodicity_a_to_b: 3.6968343941623516e-09
    periodicity_b_to_a: 3.2724845056009144e-09
    average_sagittal_velocity_mps: 1.0
    average_lateral_velocity_mps: 0.3000000000000001
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_30_h_p0_10
step_cost:
  total: 5169.089427982713
  torque: 4978.287007485766
  posture: 190.8024204969467
problem_key: f4feabf99accaa7e
