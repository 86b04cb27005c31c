problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.2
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
iterations: 8
solve_time_s: 4.488624825004081
dynamics_time_s: 1.0975902200079872
cost:
  total: 4289.388255659812
  torque: 4208.568830607044
  posture: 80.81942505276712
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.5269928021209864e-06
    stance_foot_height_m: 1.0572748975132273e-06
    rod_closure_m: 1.9836909892489984e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.889797768322819e-06
    average_torso_yaw_rad: 3.15616641010253e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.1250571899192169e-10
    touchdown_foot_height_m: 1.0037380648864058e-11
    impact_velocity_xy_mps: 7.373726629289479e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.739853037312059e-13
  worst_violation: 9.889797768322819e-06
  forward_simulation:
    pelvis_deviation_m: 1.4401446126508743e-05
    swing_foot_deviation_m: 0.00012115178133808744
    forward_sim_deviation_m: 0.00012115178133808744
    integrator_steps: 100
  forward_sim_deviation_m: 0.00012115178133808744
  periodicity_residual: 1.6790895562834862e-08
  dynamics_residual_N: 0.21288224598300154
  pair:
    periodicity_a_to_b: 1.4703742889921045e-08
    periodicity_b_to_a: 1.6790895562834862e-08
    average_sagittal_velocity_mps: 1.5612511283791264e-16
    average_lateral_velocity_mps: 0.20000000000000018
    average_sagittal_velocity_error_mps: 1.5612511283791264e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_m0_20_h_p0_05
step_cost:
  total: 4385.567120188703
  torque: 4304.051772451543
  posture: 81.51534773715923
problem_key: 9b1062fe915d1f8b
