problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.3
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
solve_time_s: 6.416670685001009
dynamics_time_s: 1.8169381910338416
cost:
  total: 4276.81301704121
  torque: 4102.542040002193
  posture: 174.27097703901597
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.804468906235369e-06
    stance_foot_height_m: 1.5700838186458177e-06
    rod_closure_m: 1.4977608042698876e-10
    friction_cone_N: 7.800423846490332e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.865155724379299e-06
    average_torso_yaw_rad: 6.275962443247525e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.923630432671213e-10
    touchdown_foot_height_m: 2.0229276587180323e-11
    impact_velocity_xy_mps: 9.042986498508654e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.287503933639528e-13
  worst_violation: 9.865155724379299e-06
  forward_simulation:
    pelvis_deviation_m: 9.788100114093854e-06
    swing_foot_deviation_m: 7.958553137380198e-05
    forward_sim_deviation_m: 7.958553137380198e-05
    integrator_steps: 102
  forward_sim_deviation_m: 7.958553137380198e-05
  periodicity_residual: 2.8312877375924472e-08
  dynamics_residual_N: 0.7192120878050048
  pair:
    periodicity_a_to_b: 2.8312877375924472e-08
    periodicity_b_to_a: 2.017552125366251e-08
    average_sagittal_velocity_mps: 0.9999999999999993
    average_lateral_velocity_mps: -0.3000000000000007
    average_sagittal_velocity_error_mps: 6.661338147750939e-16
    average_lateral_velocity_error_mps: 7.216449660063518e-16
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_30
step_cost:
  total: 4244.9867626899695
  torque: 4066.910632750054
  posture: 178.0761299399152
problem_key: e9bbe4fbbf1e0ba0
