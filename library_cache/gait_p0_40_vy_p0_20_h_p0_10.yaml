problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.2
  step_height_m: 0.1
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
iterations: 16
solve_time_s: 4.059289217999321
dynamics_time_s: 0.9611288639425766
cost:
  total: 4683.448265748171
  torque: 4575.548068257573
  posture: 107.90019749059762
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3633530940304617e-07
    stance_foot_height_m: 8.718820185965592e-08
    rod_closure_m: 1.3914580598850534e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.9344756886226315e-07
    average_torso_yaw_rad: 3.49144684881229e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.857599681868764e-13
    touchdown_foot_height_m: 1.5898393712632242e-13
    impact_velocity_xy_mps: 2.3255292440002573e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.6431300764452317e-14
  worst_violation: 3.49144684881229e-07
  forward_simulation:
    pelvis_deviation_m: 1.2245919632565104e-06
    swing_foot_deviation_m: 1.7917105636191964e-05
    forward_sim_deviation_m: 1.7917105636191964e-05
    integrator_steps: 103
  forward_sim_deviation_m: 1.7917105636191964e-05
  periodicity_residual: 3.808956483553061e-09
  dynamics_residual_N: 0.11159472184489161
  pair:
    periodicity_a_to_b: 3.808956483553061e-09
    periodicity_b_to_a: 3.559513572781725e-09
    average_sagittal_velocity_mps: 0.4000000000000002
    average_lateral_velocity_mps: 0.20000000000000007
    average_sagittal_velocity_error_mps: 1.6653345369377348e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_20_h_p0_10
step_cost:
  total: 4736.573575734796
  torque: 4629.507905234216
  posture: 107.06567050057956
problem_key: 4c119a6417df4e13
