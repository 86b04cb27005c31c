problem:
  speed_mps: -0.6
  lateral_speed_mps: -0.1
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
iterations: 14
solve_time_s: 8.002918917998613
dynamics_time_s: 2.045420123016811
cost:
  total: 4636.324380728388
  torque: 4502.461242083255
  posture: 133.86313864513343
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3969481095499336e-07
    stance_foot_height_m: 1.2010233541026594e-07
    rod_closure_m: 1.3614365190761646e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1578607477345305e-07
    average_torso_yaw_rad: 4.940911308651957e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.075474549995303e-11
    touchdown_foot_height_m: 3.944636284280989e-12
    impact_velocity_xy_mps: 1.3600858286832995e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.30526750203353e-14
  worst_violation: 4.940911308651957e-07
  forward_simulation:
    pelvis_deviation_m: 3.0287912846297496e-07
    swing_foot_deviation_m: 3.0848559840460975e-06
    forward_sim_deviation_m: 3.0848559840460975e-06
    integrator_steps: 110
  forward_sim_deviation_m: 3.0848559840460975e-06
  periodicity_residual: 3.872479448219224e-09
  dynamics_residual_N: 0.13330327435678058
  pair:
    periodicity_a_to_b: 3.872479448219224e-09
    periodicity_b_to_a: 3.831424288947005e-09
    average_sagittal_velocity_mps: -0.5999999999999996
    average_lateral_velocity_mps: -0.10000000000000019
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 1.8041124150158794e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_p0_10_h_p0_10
step_cost:
  total: 4605.714299756666
  torque: 4474.704856949153
  posture: 131.00944280751398
problem_key: 2c2e70711687e7e5
