problem:
  speed_mps: 0.7
  step_time_s: 0.4
  num_knots: 16
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
  stance_width_m: 0.27
  solver:
    name: ipopt
    hessian: exact
    exact_mu_init: 0.0001
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 40
solve_time_s: 11.519238785999732
dynamics_time_s: 7.09933935999652
cost:
  total: 3663.3128454769912
  torque: 3541.9058957125085
  posture: 121.40694976448282
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3235786124526916e-05
    stance_foot_height_m: 7.549894541686308e-06
    rod_closure_m: 3.508926482709285e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.06772278385244e-05
    average_torso_yaw_rad: 5.442412985795335e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.104774879505202e-13
    touchdown_foot_height_m: 2.638118890008201e-12
    impact_velocity_xy_mps: 1.7371732698168163e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.2543299732215019e-11
  worst_violation: 8.06772278385244e-05
  forward_simulation:
    pelvis_deviation_m: 0.00010240019390577893
    swing_foot_deviation_m: 0.0024626389639777445
    forward_sim_deviation_m: 0.0024626389639777445
    integrator_steps: 171
  forward_sim_deviation_m: 0.0024626389639777445
  periodicity_residual: 3.890904265446693e-10
  dynamics_residual_N: 2.5077048425614006
initial_guess: warm-primal-dual
problem_key: b28977db05b4b283
