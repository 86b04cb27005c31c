problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.0
  step_height_m: 0.05
  step_time_s: 0.4
  num_knots: 11
  refined_end_intervals: 2
  collocation: lobatto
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
    cold_start: auto
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    banded_stage_mu_init: 1.0e-07
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 26
solve_time_s: 5.0443595579999965
dynamics_time_s: 1.751892794010928
cost:
  total: 4101.868654448599
  torque: 4009.3659827855886
  posture: 92.50267166301076
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.083670284015799e-08
    stance_foot_height_m: 7.700101881807919e-08
    rod_closure_m: 6.192291124307303e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.08518379748165e-08
    average_torso_yaw_rad: 2.817438074403017e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.776432867631349e-11
    touchdown_foot_height_m: 5.131506330968705e-12
    impact_velocity_xy_mps: 5.903973976373322e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 6.744604874597826e-15
    unit_quaternion: 5.8331117713805725e-12
  worst_violation: 2.817438074403017e-07
  forward_simulation:
    pelvis_deviation_m: 6.583927309599555e-08
    swing_foot_deviation_m: 2.1584258532220302e-06
    forward_sim_deviation_m: 2.1584258532220302e-06
    integrator_steps: 112
  forward_sim_deviation_m: 2.1584258532220302e-06
  periodicity_residual: 4.032340128468093e-09
  dynamics_residual_N: 0.05149812851594149
initial_guess: warm-primal-dual
problem_key: cfc100a8fe2ef42e
