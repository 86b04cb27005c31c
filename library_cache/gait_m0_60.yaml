problem:
  speed_mps: -0.6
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
iterations: 18
solve_time_s: 5.606138675999773
dynamics_time_s: 3.219764452000163
cost:
  total: 3646.6427348104185
  torque: 3533.469900732857
  posture: 113.17283407756156
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.3053838047775175e-05
    stance_foot_height_m: 9.290088587306233e-06
    rod_closure_m: 4.748919035790777e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 1.4386532267457453e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.127049826157294e-05
    average_torso_yaw_rad: 1.2356092282580491e-06
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.1849347069925037e-11
    touchdown_foot_height_m: 3.787976182723085e-11
    impact_velocity_xy_mps: 4.921334978424952e-09
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.2434497875801753e-14
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 7.240386068474436e-11
  worst_violation: 8.127049826157294e-05
  forward_simulation:
    pelvis_deviation_m: 0.00026679449576065095
    swing_foot_deviation_m: 0.0029775464138277375
    forward_sim_deviation_m: 0.0029775464138277375
    integrator_steps: 188
  forward_sim_deviation_m: 0.0029775464138277375
  periodicity_residual: 4.80918371792427e-09
  dynamics_residual_N: 5.0788276417851606
initial_guess: warm-primal-dual
problem_key: 8a7cafb52854c53d
