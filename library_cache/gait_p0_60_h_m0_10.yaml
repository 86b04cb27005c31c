problem:
  speed_mps: 0.6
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
iterations: 8
solve_time_s: 1.969796747995133
dynamics_time_s: 0.5306970250676386
cost:
  total: 4466.803649664135
  torque: 4333.1427940689555
  posture: 133.66085559517944
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.9130281424944995e-06
    stance_foot_height_m: 1.1568551902957358e-06
    rod_closure_m: 1.3570122803230333e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0123110784582137e-05
    average_torso_yaw_rad: 4.390161886325475e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.548735319741925e-10
    touchdown_foot_height_m: 2.5848462259503435e-11
    impact_velocity_xy_mps: 2.253380468331123e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.2212453270876722e-15
    unit_quaternion: 7.474021401776554e-13
  worst_violation: 1.0123110784582137e-05
  forward_simulation:
    pelvis_deviation_m: 5.6304975117505395e-06
    swing_foot_deviation_m: 2.2659588857489355e-05
    forward_sim_deviation_m: 2.2659588857489355e-05
    integrator_steps: 102
  forward_sim_deviation_m: 2.2659588857489355e-05
  periodicity_residual: 2.0390309662943196e-08
  dynamics_residual_N: 0.351299812000466
initial_guess: warm-primal-dual
problem_key: e8a2740b2c5d5b88
