problem:
  speed_mps: -0.6
  lateral_speed_mps: -0.1
  step_height_m: 0.05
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
solve_time_s: 5.2174240829990595
dynamics_time_s: 1.2663974870447419
cost:
  total: 4210.351482789107
  torque: 4076.6735372919793
  posture: 133.67794549712755
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0522346419183926e-07
    stance_foot_height_m: 1.0377408051626125e-07
    rod_closure_m: 7.289979730984442e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.141202799807631e-07
    average_torso_yaw_rad: 4.705136282662486e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.23199346782137e-11
    touchdown_foot_height_m: 3.242385526736058e-12
    impact_velocity_xy_mps: 1.1591783088960028e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.4876988529977098e-14
  worst_violation: 4.705136282662486e-07
  forward_simulation:
    pelvis_deviation_m: 2.346932066682891e-07
    swing_foot_deviation_m: 2.621442443306904e-06
    forward_sim_deviation_m: 2.621442443306904e-06
    integrator_steps: 107
  forward_sim_deviation_m: 2.621442443306904e-06
  periodicity_residual: 4.070686121515621e-09
  dynamics_residual_N: 0.15860773396291172
  pair:
    periodicity_a_to_b: 4.070686121515621e-09
    periodicity_b_to_a: 3.981658891483164e-09
    average_sagittal_velocity_mps: -0.6000000000000001
    average_lateral_velocity_mps: -0.09999999999999983
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.8041124150158794e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_p0_10_h_p0_05
step_cost:
  total: 4182.666129443468
  torque: 4051.2903572580085
  posture: 131.37577218545928
problem_key: 88613d7bb75325e1
