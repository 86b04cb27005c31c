problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.1
  step_height_m: 0.0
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
iterations: 15
solve_time_s: 7.974004651005089
dynamics_time_s: 2.192440945036651
cost:
  total: 3765.107731851799
  torque: 3663.0732160439475
  posture: 102.03451580785216
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7462536089085656e-06
    stance_foot_height_m: 4.5468949073229625e-07
    rod_closure_m: 1.1898027008072631e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.151877930746516e-06
    average_torso_yaw_rad: 3.317227841265029e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.278060270416276e-12
    touchdown_foot_height_m: 1.1073850170184585e-12
    impact_velocity_xy_mps: 6.127320872906239e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.5793590313915047e-13
  worst_violation: 9.151877930746516e-06
  forward_simulation:
    pelvis_deviation_m: 5.706552508694331e-06
    swing_foot_deviation_m: 3.2391912746021575e-05
    forward_sim_deviation_m: 3.2391912746021575e-05
    integrator_steps: 100
  forward_sim_deviation_m: 3.2391912746021575e-05
  periodicity_residual: 2.638110507824365e-08
  dynamics_residual_N: 0.29156361013893317
  pair:
    periodicity_a_to_b: 2.0865486005661182e-08
    periodicity_b_to_a: 2.638110507824365e-08
    average_sagittal_velocity_mps: 0.399999999999999
    average_lateral_velocity_mps: 0.1000000000000001
    average_sagittal_velocity_error_mps: 9.992007221626409e-16
    average_lateral_velocity_error_mps: 9.71445146547012e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_m0_10
step_cost:
  total: 3760.7216704535454
  torque: 3661.3182253545124
  posture: 99.40344509903287
problem_key: bb12d779f51394a2
