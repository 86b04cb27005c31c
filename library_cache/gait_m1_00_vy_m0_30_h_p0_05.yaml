problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.3
  step_height_m: 0.05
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
solve_time_s: 3.792180816999462
dynamics_time_s: 0.9414557300042361
cost:
  total: 4552.139798110332
  torque: 4380.516459583636
  posture: 171.62333852669684
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3785813456762552e-07
    stance_foot_height_m: 1.378549648878291e-07
    rod_closure_m: 1.4677814519359345e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1080001987964755e-07
    average_torso_yaw_rad: 1.7010325451156938e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.586579924363733e-11
    touchdown_foot_height_m: 3.572836471121832e-12
    impact_velocity_xy_mps: 1.202320881743546e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.0619951019161817e-13
  worst_violation: 2.1080001987964755e-07
  forward_simulation:
    pelvis_deviation_m: 9.198637630653422e-08
    swing_foot_deviation_m: 2.0614858161767007e-06
    forward_sim_deviation_m: 2.0614858161767007e-06
    integrator_steps: 104
  forward_sim_deviation_m: 2.0614858161767007e-06
  periodicity_residual: 4.2396629540419895e-09
  dynamics_residual_N: 0.10234384498059335
  pair:
    periodicity_a_to_b: 4.2396629540419895e-09
    periodicity_b_to_a: 3.86448573141962e-09
    average_sagittal_velocity_mps: -1.0000000000000002
    average_lateral_velocity_mps: -0.3000000000000001
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_30_h_p0_05
step_cost:
  total: 4465.524298822616
  torque: 4301.240892533526
  posture: 164.28340628909098
problem_key: 552274216df3caf8
