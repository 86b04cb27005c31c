problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.0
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
iterations: 13
solve_time_s: 2.1793368330036174
dynamics_time_s: 0.7040582409972558
cost:
  total: 4479.637085041795
  torque: 4348.930504328424
  posture: 130.7065807133716
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.5532140103257106e-06
    stance_foot_height_m: 1.9585133342256422e-06
    rod_closure_m: 2.9674929180600884e-10
    friction_cone_N: 2.7026288654472268e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2826218589233322e-05
    average_torso_yaw_rad: 2.622775691486605e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.6266140860429116e-11
    touchdown_foot_height_m: 2.402716914318148e-12
    impact_velocity_xy_mps: 9.230394226733551e-13
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.220446049250313e-16
    unit_quaternion: 1.3344880755994382e-13
  worst_violation: 1.2826218589233322e-05
  forward_simulation:
    pelvis_deviation_m: 2.1659619271052783e-05
    swing_foot_deviation_m: 0.0002760475001287714
    forward_sim_deviation_m: 0.0002760475001287714
    integrator_steps: 104
  forward_sim_deviation_m: 0.0002760475001287714
  periodicity_residual: 6.385009798659524e-08
  dynamics_residual_N: 0.4073236838138019
initial_guess: warm-primal-dual
problem_key: a57f2be0f12df8e8
