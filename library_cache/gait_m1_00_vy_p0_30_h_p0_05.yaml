problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.3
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
iterations: 26
solve_time_s: 20.310903566998604
dynamics_time_s: 5.249449280025146
cost:
  total: 4563.606763817811
  torque: 4392.977705025635
  posture: 170.62905879217607
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.6957347290950127e-06
    stance_foot_height_m: 2.42007347051737e-06
    rod_closure_m: 3.768441114715415e-10
    friction_cone_N: 2.6089943123925257e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4979987878923883e-05
    average_torso_yaw_rad: 1.9342236794216497e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.239456138036545e-11
    touchdown_foot_height_m: 2.0572710202060307e-12
    impact_velocity_xy_mps: 2.3523405445757817e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.769962616701378e-15
  worst_violation: 1.4979987878923883e-05
  forward_simulation:
    pelvis_deviation_m: 2.3261062332561174e-05
    swing_foot_deviation_m: 0.0003487373326009982
    forward_sim_deviation_m: 0.0003487373326009982
    integrator_steps: 101
  forward_sim_deviation_m: 0.0003487373326009982
  periodicity_residual: 1.5979845228164535e-06
  dynamics_residual_N: 0.5558215772953687
  pair:
    periodicity_a_to_b: 1.5979845228164535e-06
    periodicity_b_to_a: 2.5453668173192057e-08
    average_sagittal_velocity_mps: -0.9999999999999999
    average_lateral_velocity_mps: 0.2999999999999994
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 6.106226635438361e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_m0_30_h_p0_05
step_cost:
  total: 4650.770793666339
  torque: 4473.758028920855
  posture: 177.01276474548416
problem_key: 3627db5812d54337
