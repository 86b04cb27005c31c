problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.1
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
iterations: 23
solve_time_s: 15.845572372003517
dynamics_time_s: 4.219798399950378
cost:
  total: 3704.6664750057153
  torque: 3600.9977783185077
  posture: 103.66869668720773
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.8215058565501652e-06
    stance_foot_height_m: 5.136399252175794e-07
    rod_closure_m: 1.387999715163346e-10
    friction_cone_N: 2.553938222691074e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.315287448397194e-06
    average_torso_yaw_rad: 2.6742304058311687e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.91864398724177e-11
    touchdown_foot_height_m: 7.2189892952323476e-12
    impact_velocity_xy_mps: 6.118628173568119e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.6586731987899839e-13
  worst_violation: 9.315287448397194e-06
  forward_simulation:
    pelvis_deviation_m: 9.337483592555197e-06
    swing_foot_deviation_m: 8.569351423462735e-05
    forward_sim_deviation_m: 8.569351423462735e-05
    integrator_steps: 101
  forward_sim_deviation_m: 8.569351423462735e-05
  periodicity_residual: 1.6009899755919932e-07
  dynamics_residual_N: 0.20455158674703355
  pair:
    periodicity_a_to_b: 1.6009899755919932e-07
    periodicity_b_to_a: 3.3476430350010133e-08
    average_sagittal_velocity_mps: -0.4000000000000002
    average_lateral_velocity_mps: -0.09999999999999956
    average_sagittal_velocity_error_mps: 1.6653345369377348e-16
    average_lateral_velocity_error_mps: 4.440892098500626e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_p0_10
step_cost:
  total: 3687.408177194426
  torque: 3586.0922660798733
  posture: 101.31591111455295
problem_key: 07c18d88abcf9c9d
