problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.3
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
iterations: 13
solve_time_s: 9.055483007003204
dynamics_time_s: 2.2859484560467536
cost:
  total: 4972.757373420769
  torque: 4799.4891013885
  posture: 173.26827203226975
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.9964282832463098e-07
    stance_foot_height_m: 1.9963882773310626e-07
    rod_closure_m: 1.7791290662927395e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 7.691703148796081e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3389669173079037e-07
    average_torso_yaw_rad: 1.47700274433964e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.391536441674727e-11
    touchdown_foot_height_m: 7.312386807178939e-12
    impact_velocity_xy_mps: 1.5873729414250803e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.7319479184152442e-14
  worst_violation: 7.691703148796081e-05
  forward_simulation:
    pelvis_deviation_m: 6.415814379587582e-07
    swing_foot_deviation_m: 5.341177586771162e-06
    forward_sim_deviation_m: 5.341177586771162e-06
    integrator_steps: 108
  forward_sim_deviation_m: 5.341177586771162e-06
  periodicity_residual: 4.1805521266979895e-09
  dynamics_residual_N: 0.07367994442401127
  pair:
    periodicity_a_to_b: 3.878592669259717e-09
    periodicity_b_to_a: 4.1805521266979895e-09
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: 0.2999999999999999
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_m0_30_h_p0_10
step_cost:
  total: 5066.200228715453
  torque: 4884.1558809767375
  posture: 182.04434773871535
problem_key: 83abb29cf02936b0
