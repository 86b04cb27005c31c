problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.0
  step_height_m: -0.1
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
iterations: 29
solve_time_s: 5.621707853999396
dynamics_time_s: 1.4306469510338502
cost:
  total: 4532.262579662536
  torque: 4388.106301635975
  posture: 144.15627802656135
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.064718923487253e-06
    stance_foot_height_m: 2.561562010360008e-06
    rod_closure_m: 2.0028501079849548e-10
    friction_cone_N: 2.073356462533421e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1601252142201894e-05
    average_torso_yaw_rad: 2.6075763770233226e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.1522725953539763e-11
    touchdown_foot_height_m: 2.1563306695782103e-12
    impact_velocity_xy_mps: 5.857536677922326e-13
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    unit_quaternion: 5.981881656680343e-13
  worst_violation: 1.1601252142201894e-05
  forward_simulation:
    pelvis_deviation_m: 1.5004768121683447e-05
    swing_foot_deviation_m: 0.0001579374093040636
    forward_sim_deviation_m: 0.0001579374093040636
    integrator_steps: 99
  forward_sim_deviation_m: 0.0001579374093040636
  periodicity_residual: 4.278508891619737e-08
  dynamics_residual_N: 0.31323131076841193
initial_guess: warm-primal-dual
problem_key: 830197ab8ce64b64
