problem:
  speed_mps: 0.6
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
iterations: 12
solve_time_s: 2.06612141700316
dynamics_time_s: 0.5897843720231322
cost:
  total: 3849.6904674043094
  torque: 3723.675669449265
  posture: 126.01479795504416
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7975048999599452e-06
    stance_foot_height_m: 7.872443717818478e-07
    rod_closure_m: 1.17441056879386e-10
    friction_cone_N: 1.1486512240251036e-05
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.064176323589317e-06
    average_torso_yaw_rad: 5.057734176719571e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.7290393434330906e-10
    touchdown_foot_height_m: 1.6195877972080552e-11
    impact_velocity_xy_mps: 1.5363972594162334e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.9976021664879227e-15
    unit_quaternion: 4.820810417527355e-12
  worst_violation: 1.1486512240251036e-05
  forward_simulation:
    pelvis_deviation_m: 7.457028979511362e-06
    swing_foot_deviation_m: 3.854866596276373e-05
    forward_sim_deviation_m: 3.854866596276373e-05
    integrator_steps: 100
  forward_sim_deviation_m: 3.854866596276373e-05
  periodicity_residual: 1.2634616173290425e-06
  dynamics_residual_N: 0.4366991353937255
initial_guess: warm-primal-dual
problem_key: b95a1bd285796025
