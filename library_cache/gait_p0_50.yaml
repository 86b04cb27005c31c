problem:
  speed_mps: 0.5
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
iterations: 32
solve_time_s: 9.149539817999994
dynamics_time_s: 5.669704886997351
cost:
  total: 3558.615245706027
  torque: 3441.4734667667663
  posture: 117.14177893926083
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2452200490301046e-05
    stance_foot_height_m: 5.377902268212387e-06
    rod_closure_m: 3.004875237522242e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.071340891965883e-05
    average_torso_yaw_rad: 5.138725388915619e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.781649486935631e-13
    touchdown_foot_height_m: 1.2313206010361455e-12
    impact_velocity_xy_mps: 8.260471646981404e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1657341758564144e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 7.58815232870802e-12
  worst_violation: 8.071340891965883e-05
  forward_simulation:
    pelvis_deviation_m: 0.00012715189178761992
    swing_foot_deviation_m: 0.002501738335095785
    forward_sim_deviation_m: 0.002501738335095785
    integrator_steps: 169
  forward_sim_deviation_m: 0.002501738335095785
  periodicity_residual: 2.2812013389383878e-10
  dynamics_residual_N: 2.012841578262554
initial_guess: warm-primal-dual
problem_key: 032c15fdb25403da
