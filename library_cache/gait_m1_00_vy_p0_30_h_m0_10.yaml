problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.3
  step_height_m: -0.1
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
iterations: 18
solve_time_s: 9.790142081998056
dynamics_time_s: 2.969615211019118
cost:
  total: 4620.485858868056
  torque: 4432.623243524195
  posture: 187.86261534386156
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.3251583265586637e-06
    stance_foot_height_m: 3.2861973837186587e-06
    rod_closure_m: 1.5971335365350114e-10
    friction_cone_N: 3.54982870099223e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5378103200947497e-05
    average_torso_yaw_rad: 1.7919052048708146e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.999911589066037e-11
    touchdown_foot_height_m: 7.66327279411172e-12
    impact_velocity_xy_mps: 2.1534329874839386e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.6282088444750116e-13
  worst_violation: 1.5378103200947497e-05
  forward_simulation:
    pelvis_deviation_m: 1.5746977096161317e-05
    swing_foot_deviation_m: 0.00019430144049605822
    forward_sim_deviation_m: 0.00019430144049605822
    integrator_steps: 97
  forward_sim_deviation_m: 0.00019430144049605822
  periodicity_residual: 2.0786537512362813e-06
  dynamics_residual_N: 0.42139072025765856
  pair:
    periodicity_a_to_b: 2.0786537512362813e-06
    periodicity_b_to_a: 2.455041370197364e-08
    average_sagittal_velocity_mps: -1.0000000000000004
    average_lateral_velocity_mps: 0.30000000000000066
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 6.661338147750939e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_m0_30_h_m0_10
step_cost:
  total: 4576.8051175562005
  torque: 4388.9952385332335
  posture: 187.80987902296718
problem_key: 2806579ad94a96dc
