problem:
  speed_mps: -0.8
  lateral_speed_mps: -0.3
  step_height_m: 0.1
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
iterations: 21
solve_time_s: 18.842620524999802
dynamics_time_s: 6.184368911970523
cost:
  total: 4838.321693873446
  torque: 4665.88628477476
  posture: 172.43540909868648
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.9830264314245625e-06
    stance_foot_height_m: 2.207777142548828e-06
    rod_closure_m: 3.17638582103541e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3930004754262297e-05
    average_torso_yaw_rad: 4.45225309793568e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.232804627038003e-13
    touchdown_foot_height_m: 9.588579930053243e-13
    impact_velocity_xy_mps: 3.0505112325052153e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.774758283725532e-15
  worst_violation: 1.3930004754262297e-05
  forward_simulation:
    pelvis_deviation_m: 2.1688962976702525e-05
    swing_foot_deviation_m: 0.0002222199897724833
    forward_sim_deviation_m: 0.0002222199897724833
    integrator_steps: 103
  forward_sim_deviation_m: 0.0002222199897724833
  periodicity_residual: 2.00681454365359e-06
  dynamics_residual_N: 0.4744601765923733
  pair:
    periodicity_a_to_b: 2.350636885140034e-08
    periodicity_b_to_a: 2.00681454365359e-06
    average_sagittal_velocity_mps: -0.7999999999999999
    average_lateral_velocity_mps: -0.30000000000000054
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-16
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_p0_30_h_p0_10
step_cost:
  total: 4754.959230927773
  torque: 4589.263828375674
  posture: 165.69540255209932
problem_key: be633d1e5ae4f833
