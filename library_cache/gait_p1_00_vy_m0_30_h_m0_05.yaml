problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.3
  step_height_m: -0.05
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
iterations: 15
solve_time_s: 4.626585471996805
dynamics_time_s: 1.0306197050158517
cost:
  total: 4542.870709768498
  torque: 4363.339012599814
  posture: 179.53169716868507
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7693418452591203e-07
    stance_foot_height_m: 1.2287238486397012e-07
    rod_closure_m: 5.874056796528748e-11
    friction_cone_N: 2.9797254380535302e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1487651176213685e-07
    average_torso_yaw_rad: 4.718464133475486e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.475921815477755e-12
    touchdown_foot_height_m: 4.670153153085721e-13
    impact_velocity_xy_mps: 6.619815806629958e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.6653345369377348e-14
  worst_violation: 4.718464133475486e-07
  forward_simulation:
    pelvis_deviation_m: 4.428316482184058e-07
    swing_foot_deviation_m: 4.226281187016705e-06
    forward_sim_deviation_m: 4.226281187016705e-06
    integrator_steps: 107
  forward_sim_deviation_m: 4.226281187016705e-06
  periodicity_residual: 4.4583834402089906e-09
  dynamics_residual_N: 0.16355990807156573
  pair:
    periodicity_a_to_b: 4.411863319120357e-09
    periodicity_b_to_a: 4.4583834402089906e-09
    average_sagittal_velocity_mps: 1.0
    average_lateral_velocity_mps: -0.29999999999999993
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_30_h_m0_05
step_cost:
  total: 4631.562364091642
  torque: 4444.9456112268845
  posture: 186.6167528647577
problem_key: bdbf26603c3c1d41
