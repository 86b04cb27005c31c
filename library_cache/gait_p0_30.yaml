problem:
  speed_mps: 0.3
  lateral_speed_mps: 0.0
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
iterations: 15
solve_time_s: 1.8180236929983948
dynamics_time_s: 0.5066535390214995
cost:
  total: 3711.153480141312
  torque: 3612.6645784117663
  posture: 98.48890172954556
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.935172012529801e-08
    stance_foot_height_m: 4.743569127080294e-08
    rod_closure_m: 2.912181606973263e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2202215289783182e-07
    average_torso_yaw_rad: 3.227990803177311e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.4636492108323896e-12
    touchdown_foot_height_m: 4.980876822102687e-13
    impact_velocity_xy_mps: 9.872857392734247e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 4.440892098500626e-16
    unit_quaternion: 1.7548185127225224e-12
  worst_violation: 3.227990803177311e-07
  forward_simulation:
    pelvis_deviation_m: 1.0537169037106393e-07
    swing_foot_deviation_m: 1.5301110786886356e-06
    forward_sim_deviation_m: 1.5301110786886356e-06
    integrator_steps: 105
  forward_sim_deviation_m: 1.5301110786886356e-06
  periodicity_residual: 4.396909947246286e-09
  dynamics_residual_N: 0.04089756172189141
initial_guess: warm-primal-dual
problem_key: dd301586bc4742c8
