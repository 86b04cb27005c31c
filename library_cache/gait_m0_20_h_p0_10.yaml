problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.0
  step_height_m: 0.1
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
solve_time_s: 1.9126598209986696
dynamics_time_s: 0.49925194599927636
cost:
  total: 4541.919239324779
  torque: 4446.399427734701
  posture: 95.5198115900779
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.289232016131071e-06
    stance_foot_height_m: 1.3177371629355394e-06
    rod_closure_m: 3.036610962681152e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1026946487044789e-05
    average_torso_yaw_rad: 3.5099808619616494e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.8698057148056131e-10
    touchdown_foot_height_m: 1.8069129525954963e-11
    impact_velocity_xy_mps: 4.2166681257782557e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 5.717648576819556e-15
    unit_quaternion: 3.178346474896898e-12
  worst_violation: 1.1026946487044789e-05
  forward_simulation:
    pelvis_deviation_m: 1.92842155722618e-05
    swing_foot_deviation_m: 0.00015528723857977474
    forward_sim_deviation_m: 0.00015528723857977474
    integrator_steps: 102
  forward_sim_deviation_m: 0.00015528723857977474
  periodicity_residual: 2.416968425400512e-08
  dynamics_residual_N: 0.2470550281317916
initial_guess: warm-primal-dual
problem_key: 0eb81c0790cb6492
