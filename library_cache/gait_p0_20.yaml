problem:
  speed_mps: 0.2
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
iterations: 27
solve_time_s: 8.535225375999744
dynamics_time_s: 5.00156144599805
cost:
  total: 3512.018440154948
  torque: 3439.228721114592
  posture: 72.78971904035578
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.061670624670558e-06
    stance_foot_height_m: 2.659063773752246e-06
    rod_closure_m: 2.1284907170127099e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.328283729423994e-05
    average_torso_yaw_rad: 3.864658525528286e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.487347011029293e-12
    touchdown_foot_height_m: 2.0542179068883115e-12
    impact_velocity_xy_mps: 1.1835826069228617e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 4.996003610813204e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 6.158629162200668e-12
  worst_violation: 8.328283729423994e-05
  forward_simulation:
    pelvis_deviation_m: 0.0001871138525391651
    swing_foot_deviation_m: 0.002715953856191214
    forward_sim_deviation_m: 0.002715953856191214
    integrator_steps: 169
  forward_sim_deviation_m: 0.002715953856191214
  periodicity_residual: 2.0228796415722172e-10
  dynamics_residual_N: 1.5382144950830412
initial_guess: warm-primal-dual
problem_key: ee9336f837edb82c
