problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.2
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
iterations: 16
solve_time_s: 8.72470564100513
dynamics_time_s: 2.0027150140012964
cost:
  total: 3820.1141186487657
  torque: 3748.001696804655
  posture: 72.11242184411103
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.666661488991977e-08
    stance_foot_height_m: 4.872584646181677e-08
    rod_closure_m: 3.471645193542372e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 5.2760466442465104e-08
    average_torso_yaw_rad: 2.822695349636792e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2974887640351507e-12
    touchdown_foot_height_m: 3.2151364903754143e-13
    impact_velocity_xy_mps: 9.929171851039142e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.2676973066591017e-13
  worst_violation: 2.822695349636792e-07
  forward_simulation:
    pelvis_deviation_m: 5.3090388547812595e-08
    swing_foot_deviation_m: 1.5384441706632902e-06
    forward_sim_deviation_m: 1.5384441706632902e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.5384441706632902e-06
  periodicity_residual: 4.184726731804034e-09
  dynamics_residual_N: 0.02790131541316132
  pair:
    periodicity_a_to_b: 3.99638705461669e-09
    periodicity_b_to_a: 4.184726731804034e-09
    average_sagittal_velocity_mps: -0.19999999999999996
    average_lateral_velocity_mps: 0.1999999999999999
    average_sagittal_velocity_error_mps: 5.551115123125783e-17
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_20
step_cost:
  total: 3836.208348053222
  torque: 3764.8411190422585
  posture: 71.36722901096368
problem_key: ea9555e9a050aa4e
