problem:
  speed_mps: 0.2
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
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
  lift_off_pitch_rate: true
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
iterations: 22
solve_time_s: 7.28817166799854
dynamics_time_s: 2.2032628979941364
cost:
  total: 3707.114788637649
  torque: 3626.375388410489
  posture: 80.73940022715966
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0901812826101818e-06
    stance_foot_height_m: 3.409368896992171e-07
    rod_closure_m: 1.3171275181633746e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.121186325727433e-06
    average_torso_yaw_rad: 2.5817971832778125e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.4365153634256033e-10
    touchdown_foot_height_m: 1.3354747863125738e-11
    impact_velocity_xy_mps: 4.989936241983628e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 3.608224830031759e-16
    unit_quaternion: 7.901457266257239e-12
  worst_violation: 9.121186325727433e-06
  forward_simulation:
    pelvis_deviation_m: 9.051382212557338e-06
    swing_foot_deviation_m: 4.8016386192998915e-05
    forward_sim_deviation_m: 4.8016386192998915e-05
    integrator_steps: 219
  forward_sim_deviation_m: 4.8016386192998915e-05
  periodicity_residual: 1.693615403475235e-08
  dynamics_residual_N: 0.29360372094691733
initial_guess: warm-primal-dual
problem_key: 7d0e82943442e95c
