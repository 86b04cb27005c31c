problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.1
  step_height_m: 0.0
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
solve_time_s: 3.9461321939961636
dynamics_time_s: 0.8732798700002604
cost:
  total: 4002.783263622361
  torque: 3866.450159095142
  posture: 136.33310452721872
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5457587823619612e-07
    stance_foot_height_m: 1.3017697986228427e-07
    rod_closure_m: 5.2970738906310544e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.568352066066463e-07
    average_torso_yaw_rad: 5.197965124883845e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.746279383969383e-13
    touchdown_foot_height_m: 4.942227183057923e-13
    impact_velocity_xy_mps: 7.732400006746354e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-16
  worst_violation: 5.197965124883845e-07
  forward_simulation:
    pelvis_deviation_m: 3.963962090736063e-07
    swing_foot_deviation_m: 3.5039211693076822e-06
    forward_sim_deviation_m: 3.5039211693076822e-06
    integrator_steps: 99
  forward_sim_deviation_m: 3.5039211693076822e-06
  periodicity_residual: 4.287706634187316e-09
  dynamics_residual_N: 0.11924754570387819
  pair:
    periodicity_a_to_b: 4.287424637539061e-09
    periodicity_b_to_a: 4.287706634187316e-09
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: -0.10000000000000006
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_80_vy_p0_10
step_cost:
  total: 3993.0598375795475
  torque: 3855.5352936987347
  posture: 137.52454388081293
problem_key: cfbcc5fb9ceb5646
