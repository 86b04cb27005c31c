problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.1
  step_height_m: -0.05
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
iterations: 15
solve_time_s: 7.11959402699722
dynamics_time_s: 1.8385798030212754
cost:
  total: 3985.620318214871
  torque: 3875.1621639835685
  posture: 110.4581542313021
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0804433170641392e-06
    stance_foot_height_m: 9.906696391906444e-07
    rod_closure_m: 1.1023260082509978e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.487433238655299e-06
    average_torso_yaw_rad: 2.6233772024473285e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.547679175572688e-12
    touchdown_foot_height_m: 1.3047757319029074e-12
    impact_velocity_xy_mps: 2.7071678232459817e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2589929099249275e-13
  worst_violation: 9.487433238655299e-06
  forward_simulation:
    pelvis_deviation_m: 8.219821831170003e-06
    swing_foot_deviation_m: 8.189588653416631e-05
    forward_sim_deviation_m: 8.189588653416631e-05
    integrator_steps: 101
  forward_sim_deviation_m: 8.189588653416631e-05
  periodicity_residual: 7.389390565409881e-08
  dynamics_residual_N: 0.16635369649184284
  pair:
    periodicity_a_to_b: 2.715742022929568e-08
    periodicity_b_to_a: 7.389390565409881e-08
    average_sagittal_velocity_mps: -0.40000000000000324
    average_lateral_velocity_mps: 0.09999999999999871
    average_sagittal_velocity_error_mps: 3.219646771412954e-15
    average_lateral_velocity_error_mps: 1.2906342661267445e-15
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_m0_10_h_m0_05
step_cost:
  total: 3970.1032992819337
  torque: 3857.921322964892
  posture: 112.18197631704139
problem_key: 68e6ee1270cc6bc4
