problem:
  speed_mps: 0.5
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
iterations: 29
solve_time_s: 7.312496441001713
dynamics_time_s: 1.8579868079614243
cost:
  total: 4202.368119447302
  torque: 4039.4357283690133
  posture: 162.93239107828913
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.815462473361514e-08
    stance_foot_height_m: 7.967601485525666e-08
    rod_closure_m: 5.889821963478425e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.044584290725678e-08
    average_torso_yaw_rad: 1.893730026345788e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.712083804872283e-12
    touchdown_foot_height_m: 9.193618089042843e-13
    impact_velocity_xy_mps: 1.1747366968073436e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.23945339839338e-14
  worst_violation: 1.893730026345788e-07
  forward_simulation:
    pelvis_deviation_m: 1.89398856006283e-07
    swing_foot_deviation_m: 1.963633416540994e-06
    forward_sim_deviation_m: 1.963633416540994e-06
    integrator_steps: 109
  forward_sim_deviation_m: 1.963633416540994e-06
  periodicity_residual: 4.406821796365534e-09
  dynamics_residual_N: 0.07787875368278208
  pair:
    periodicity_a_to_b: 4.406821796365534e-09
    periodicity_b_to_a: 4.329134606351204e-09
    average_sagittal_velocity_mps: 0.49999999999999867
    average_lateral_velocity_mps: -0.30000000000000027
    average_sagittal_velocity_error_mps: 1.3322676295501878e-15
    average_lateral_velocity_error_mps: 2.7755575615628914e-16
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_p0_30_h_m0_05
step_cost:
  total: 4280.454158194145
  torque: 4109.429795215933
  posture: 171.02436297821183
problem_key: 2fde4d21771c5ab7
