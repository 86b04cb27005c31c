problem:
  speed_mps: -0.5
  lateral_speed_mps: -0.3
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
iterations: 21
solve_time_s: 5.754154399000981
dynamics_time_s: 1.4129272729842342
cost:
  total: 4371.018306978769
  torque: 4206.834667065908
  posture: 164.18363991286049
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6320574706962798e-07
    stance_foot_height_m: 1.5550329289515386e-07
    rod_closure_m: 1.1574385894164152e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.8129188104691938e-07
    average_torso_yaw_rad: 2.335450145676387e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.8406700044614714e-10
    touchdown_foot_height_m: 1.7743445601681174e-11
    impact_velocity_xy_mps: 1.687380790649229e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.348877145181177e-14
  worst_violation: 2.335450145676387e-07
  forward_simulation:
    pelvis_deviation_m: 1.2563270823672405e-07
    swing_foot_deviation_m: 6.001920585507274e-06
    forward_sim_deviation_m: 6.001920585507274e-06
    integrator_steps: 99
  forward_sim_deviation_m: 6.001920585507274e-06
  periodicity_residual: 4.443400425380162e-09
  dynamics_residual_N: 0.16750828202498624
  pair:
    periodicity_a_to_b: 4.443400425380162e-09
    periodicity_b_to_a: 4.043714696422285e-09
    average_sagittal_velocity_mps: -0.49999999999999367
    average_lateral_velocity_mps: -0.3000000000000009
    average_sagittal_velocity_error_mps: 6.328271240363392e-15
    average_lateral_velocity_error_mps: 8.881784197001252e-16
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_p0_30_h_m0_10
step_cost:
  total: 4433.509917944074
  torque: 4270.527421423211
  posture: 162.9824965208624
problem_key: 5247f1b91449b779
