problem:
  speed_mps: 0.4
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
iterations: 41
solve_time_s: 13.745388426000318
dynamics_time_s: 8.27187937599956
cost:
  total: 3525.1000535993558
  torque: 3412.1689634608774
  posture: 112.93109013847852
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1635292862979818e-05
    stance_foot_height_m: 4.428406577744459e-06
    rod_closure_m: 2.7401192426168564e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.095212157993883e-05
    average_torso_yaw_rad: 4.785113862928406e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.687758293757363e-13
    touchdown_foot_height_m: 1.234345958778249e-12
    impact_velocity_xy_mps: 5.337405517558125e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.1649348980190553e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 6.481704062366589e-12
  worst_violation: 8.095212157993883e-05
  forward_simulation:
    pelvis_deviation_m: 0.00014463502712527642
    swing_foot_deviation_m: 0.0025294063593560806
    forward_sim_deviation_m: 0.0025294063593560806
    integrator_steps: 179
  forward_sim_deviation_m: 0.0025294063593560806
  periodicity_residual: 1.279759631600541e-10
  dynamics_residual_N: 1.7483709357664416
initial_guess: warm-primal-dual
problem_key: 77501f65a7f29588
