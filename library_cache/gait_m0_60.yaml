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
    compiled: true
    exact_mu_init: 0.0001
    cold_start: touchdown_first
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
iterations: 42
solve_time_s: 8.076190451000002
dynamics_time_s: 2.0459657459982736
cost:
  total: 3622.5252296320746
  torque: 3507.1036663633417
  posture: 115.4215632687327
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.7704225133914906e-05
    stance_foot_height_m: 8.079552989141703e-06
    rod_closure_m: 4.740152714788337e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.144218234318126e-05
    average_torso_yaw_rad: 1.089288519488807e-06
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.901798386680708e-13
    touchdown_foot_height_m: 2.2957122314259948e-12
    impact_velocity_xy_mps: 3.204636556120022e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 6.87983003899717e-12
  worst_violation: 7.144218234318126e-05
  forward_simulation:
    pelvis_deviation_m: 0.000206250961733304
    swing_foot_deviation_m: 0.002353399281002028
    forward_sim_deviation_m: 0.002353399281002028
    integrator_steps: 220
  forward_sim_deviation_m: 0.002353399281002028
  periodicity_residual: 9.246625687353571e-11
  dynamics_residual_N: 4.440952314402054
initial_guess: warm-primal-dual
problem_key: 8f9c8447ca58655b
