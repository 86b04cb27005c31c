problem:
  speed_mps: -0.9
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
iterations: 21
solve_time_s: 4.278758250002284
dynamics_time_s: 1.3838125940019381
cost:
  total: 3949.802565347215
  torque: 3818.3339432432435
  posture: 131.4686221039714
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0015302417547565e-06
    stance_foot_height_m: 1.362031373478012e-06
    rod_closure_m: 1.8033663451433313e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 4.175407943204923e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.833144024978266e-06
    average_torso_yaw_rad: 4.133892387886591e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.1902127708114625e-12
    touchdown_foot_height_m: 9.66803026525298e-13
    impact_velocity_xy_mps: 1.2924404602099315e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 7.771561172376096e-16
    unit_quaternion: 2.7355895326763857e-13
  worst_violation: 4.175407943204923e-05
  forward_simulation:
    pelvis_deviation_m: 1.1466368894408869e-05
    swing_foot_deviation_m: 0.00016534434775756395
    forward_sim_deviation_m: 0.00016534434775756395
    integrator_steps: 232
  forward_sim_deviation_m: 0.00016534434775756395
  periodicity_residual: 2.992383477118388e-08
  dynamics_residual_N: 0.48274702652234147
initial_guess: warm-primal-dual
problem_key: a10b053d5e905b0c
