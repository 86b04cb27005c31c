problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.0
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
iterations: 11
solve_time_s: 1.1475806559974444
dynamics_time_s: 0.31426392999856034
cost:
  total: 3676.551411981611
  torque: 3595.807848618568
  posture: 80.74356336304312
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.4929134907332164e-06
    stance_foot_height_m: 2.876852580671607e-07
    rod_closure_m: 1.3504219964488584e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.115887231030923e-06
    average_torso_yaw_rad: 2.7379731432135247e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.300573823245397e-11
    touchdown_foot_height_m: 3.1219887786093636e-12
    impact_velocity_xy_mps: 3.697264716606696e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 5.828670879282072e-16
    unit_quaternion: 1.0682565942943256e-12
  worst_violation: 9.115887231030923e-06
  forward_simulation:
    pelvis_deviation_m: 9.989557815018962e-06
    swing_foot_deviation_m: 7.237598963117974e-05
    forward_sim_deviation_m: 7.237598963117974e-05
    integrator_steps: 99
  forward_sim_deviation_m: 7.237598963117974e-05
  periodicity_residual: 1.7627600379377384e-08
  dynamics_residual_N: 0.18416826552747345
initial_guess: warm-primal-dual
problem_key: d13ad29ba6d77bcc
