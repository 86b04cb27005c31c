problem:
  speed_mps: -0.8
  lateral_speed_mps: -0.1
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
iterations: 12
solve_time_s: 7.4246447770055966
dynamics_time_s: 2.108055544005765
cost:
  total: 4134.953749923957
  torque: 3995.8053094642137
  posture: 139.14844045974309
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.4713851483892935e-06
    stance_foot_height_m: 1.9177023923497294e-06
    rod_closure_m: 1.395072946053233e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.592657642429286e-06
    average_torso_yaw_rad: 4.988608952815297e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.822549622042465e-12
    touchdown_foot_height_m: 1.2989539999175292e-12
    impact_velocity_xy_mps: 1.458277942845143e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2656542480726785e-14
  worst_violation: 9.592657642429286e-06
  forward_simulation:
    pelvis_deviation_m: 1.1375066084261451e-05
    swing_foot_deviation_m: 0.00014551990883845186
    forward_sim_deviation_m: 0.00014551990883845186
    integrator_steps: 101
  forward_sim_deviation_m: 0.00014551990883845186
  periodicity_residual: 6.47212423099397e-08
  dynamics_residual_N: 0.41377875326907976
  pair:
    periodicity_a_to_b: 2.6444029355143783e-08
    periodicity_b_to_a: 6.47212423099397e-08
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: -0.09999999999999996
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 4.163336342344337e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_80_vy_p0_10_h_m0_05
step_cost:
  total: 4147.00837367192
  torque: 4008.187764164942
  posture: 138.82060950697777
problem_key: 3f762be5e67e6ea4
