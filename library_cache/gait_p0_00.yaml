problem:
  speed_mps: 0.0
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
iterations: 38
solve_time_s: 4.200750368996523
dynamics_time_s: 1.3062120350296027
cost:
  total: 3690.1387361381576
  torque: 3618.8105127131544
  posture: 71.32822342500337
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.254774529730224e-08
    stance_foot_height_m: 3.8179213006361845e-08
    rod_closure_m: 3.691691397023078e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.196390605925004e-08
    average_torso_yaw_rad: 2.8609438314653856e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.686826012129226e-12
    touchdown_foot_height_m: 9.929973510125478e-13
    impact_velocity_xy_mps: 8.960505080979342e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 3.469446951953614e-17
    unit_quaternion: 6.994405055138486e-14
  worst_violation: 2.8609438314653856e-07
  forward_simulation:
    pelvis_deviation_m: 8.7184772491951e-08
    swing_foot_deviation_m: 1.4193898695245975e-06
    forward_sim_deviation_m: 1.4193898695245975e-06
    integrator_steps: 109
  forward_sim_deviation_m: 1.4193898695245975e-06
  periodicity_residual: 4.501319206262622e-09
  dynamics_residual_N: 0.027273544949537154
initial_guess: cold, without the Lobatto phase bands first
problem_key: ccb30e4a61890092
