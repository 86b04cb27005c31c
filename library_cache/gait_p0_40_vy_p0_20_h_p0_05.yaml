problem:
  speed_mps: 0.4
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
iterations: 10
solve_time_s: 5.191982199998165
dynamics_time_s: 1.2918815889934194
cost:
  total: 4267.165024697257
  torque: 4168.065984568579
  posture: 99.09904012867892
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.82098557188859e-06
    stance_foot_height_m: 7.868623886284065e-07
    rod_closure_m: 1.847495489926132e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.340811821023326e-06
    average_torso_yaw_rad: 3.67120519809876e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.96604047417198e-11
    touchdown_foot_height_m: 4.7892662058401925e-12
    impact_velocity_xy_mps: 6.353084724963765e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.5799361818835678e-11
  worst_violation: 9.340811821023326e-06
  forward_simulation:
    pelvis_deviation_m: 8.086284604910043e-06
    swing_foot_deviation_m: 4.5115959177160635e-05
    forward_sim_deviation_m: 4.5115959177160635e-05
    integrator_steps: 101
  forward_sim_deviation_m: 4.5115959177160635e-05
  periodicity_residual: 2.182517366833281e-08
  dynamics_residual_N: 0.30562474375354043
  pair:
    periodicity_a_to_b: 1.7344752523129614e-08
    periodicity_b_to_a: 2.182517366833281e-08
    average_sagittal_velocity_mps: 0.4000000000000048
    average_lateral_velocity_mps: 0.1999999999999987
    average_sagittal_velocity_error_mps: 4.773959005888173e-15
    average_lateral_velocity_error_mps: 1.304512053934559e-15
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_20_h_p0_05
step_cost:
  total: 4319.176139684999
  torque: 4221.0942988754605
  posture: 98.08184080953853
problem_key: 0ab351ab99f3c70f
