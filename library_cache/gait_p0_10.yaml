problem:
  speed_mps: 0.1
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
iterations: 23
solve_time_s: 6.455860414999734
dynamics_time_s: 3.9607173029994556
cost:
  total: 3516.887117019019
  torque: 3452.02551787104
  posture: 64.86159914797896
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.540734975039487e-06
    stance_foot_height_m: 2.4547782605660595e-06
    rod_closure_m: 2.109987740084307e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.41444164381591e-05
    average_torso_yaw_rad: 4.011718205968926e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.8550689524497005e-12
    touchdown_foot_height_m: 7.465833506969943e-13
    impact_velocity_xy_mps: 3.8515191036481156e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 8.187894806610529e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 6.224132320653553e-12
  worst_violation: 8.41444164381591e-05
  forward_simulation:
    pelvis_deviation_m: 0.0002121343722467628
    swing_foot_deviation_m: 0.0027783346184936815
    forward_sim_deviation_m: 0.0027783346184936815
    integrator_steps: 177
  forward_sim_deviation_m: 0.0027783346184936815
  periodicity_residual: 3.1220737106707475e-10
  dynamics_residual_N: 1.3153583378197524
initial_guess: warm-primal-dual
problem_key: 8875a14bb5e12aec
