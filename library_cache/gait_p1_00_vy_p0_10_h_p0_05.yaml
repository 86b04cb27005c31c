problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.1
  step_height_m: 0.05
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
iterations: 10
solve_time_s: 5.295592426002258
dynamics_time_s: 1.4307191059924662
cost:
  total: 4631.170108811657
  torque: 4485.55123598733
  posture: 145.61887282432662
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.748288340834182e-06
    stance_foot_height_m: 1.6266336516981839e-06
    rod_closure_m: 2.39662512058203e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1343918810618427e-05
    average_torso_yaw_rad: 6.601102473858568e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.2543092473845004e-10
    touchdown_foot_height_m: 2.421131350960337e-11
    impact_velocity_xy_mps: 1.220191864215181e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.9392044353926394e-12
  worst_violation: 1.1343918810618427e-05
  forward_simulation:
    pelvis_deviation_m: 1.0880726930452457e-05
    swing_foot_deviation_m: 4.4640968005244944e-05
    forward_sim_deviation_m: 4.4640968005244944e-05
    integrator_steps: 102
  forward_sim_deviation_m: 4.4640968005244944e-05
  periodicity_residual: 2.5231329470187802e-08
  dynamics_residual_N: 0.6327435269513373
  pair:
    periodicity_a_to_b: 2.2275522759684918e-08
    periodicity_b_to_a: 2.5231329470187802e-08
    average_sagittal_velocity_mps: 1.0000000000000007
    average_lateral_velocity_mps: 0.10000000000000031
    average_sagittal_velocity_error_mps: 6.661338147750939e-16
    average_lateral_velocity_error_mps: 3.0531133177191805e-16
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_m0_10_h_p0_05
step_cost:
  total: 4641.363764842216
  torque: 4497.495174701797
  posture: 143.86859014041997
problem_key: fe65cc08f19555c5
