problem:
  speed_mps: -0.7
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
iterations: 19
solve_time_s: 5.359758188999876
dynamics_time_s: 3.261240248995364
cost:
  total: 3712.1907426216835
  torque: 3598.7252533134356
  posture: 113.46548930824802
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.756568471424693e-05
    stance_foot_height_m: 1.0531733101781793e-05
    rod_closure_m: 5.394567015315488e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.128705601567629e-05
    average_torso_yaw_rad: 1.2671981522097012e-06
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.54576598836833e-13
    touchdown_foot_height_m: 2.647541907929707e-12
    impact_velocity_xy_mps: 5.991293572371603e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.7856160994256243e-11
  worst_violation: 8.128705601567629e-05
  forward_simulation:
    pelvis_deviation_m: 0.0002473307996604067
    swing_foot_deviation_m: 0.0028893299401044985
    forward_sim_deviation_m: 0.0028893299401044985
    integrator_steps: 180
  forward_sim_deviation_m: 0.0028893299401044985
  periodicity_residual: 2.0055290761433753e-10
  dynamics_residual_N: 5.2865384603718795
initial_guess: warm-primal-dual
problem_key: 5752db4172091160
