problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.2
  step_height_m: 0.0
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
iterations: 13
solve_time_s: 4.755992805999995
dynamics_time_s: 1.0848361420066794
cost:
  total: 4219.699627790923
  torque: 4065.662633572693
  posture: 154.03699421823006
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7444284695911083e-07
    stance_foot_height_m: 1.7237637128103556e-07
    rod_closure_m: 7.116196520939866e-11
    friction_cone_N: 4.607130706914406e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5314125585673175e-07
    average_torso_yaw_rad: 5.822906124235052e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.806171266915744e-11
    touchdown_foot_height_m: 1.0332477928809425e-11
    impact_velocity_xy_mps: 1.665209897055986e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.651212582804874e-13
  worst_violation: 5.822906124235052e-07
  forward_simulation:
    pelvis_deviation_m: 5.060780660993773e-07
    swing_foot_deviation_m: 5.915133007207969e-06
    forward_sim_deviation_m: 5.915133007207969e-06
    integrator_steps: 101
  forward_sim_deviation_m: 5.915133007207969e-06
  periodicity_residual: 4.4495878093187e-09
  dynamics_residual_N: 0.16370120927849996
  pair:
    periodicity_a_to_b: 4.39799396900753e-09
    periodicity_b_to_a: 4.4495878093187e-09
    average_sagittal_velocity_mps: 1.0000000000000004
    average_lateral_velocity_mps: -0.20000000000000023
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 2.220446049250313e-16
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_20
step_cost:
  total: 4196.85581525205
  torque: 4040.8201260371175
  posture: 156.03568921493235
problem_key: 8fa213c834938c39
