problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.0
  step_height_m: -0.1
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
solve_time_s: 1.301470613994752
dynamics_time_s: 0.3541957139968872
cost:
  total: 4606.131527015243
  torque: 4470.631747833797
  posture: 135.49977918144572
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0732170802062466e-06
    stance_foot_height_m: 1.3759613582617347e-06
    rod_closure_m: 1.5883838688779406e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0263912495771614e-05
    average_torso_yaw_rad: 4.817239425522653e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.5665124945093864e-10
    touchdown_foot_height_m: 1.9697604658475143e-11
    impact_velocity_xy_mps: 2.3025474582549776e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.9976021664879227e-15
    unit_quaternion: 6.626255100172784e-12
  worst_violation: 1.0263912495771614e-05
  forward_simulation:
    pelvis_deviation_m: 5.950499490304338e-06
    swing_foot_deviation_m: 2.8347797502655055e-05
    forward_sim_deviation_m: 2.8347797502655055e-05
    integrator_steps: 102
  forward_sim_deviation_m: 2.8347797502655055e-05
  periodicity_residual: 2.5508738454860236e-08
  dynamics_residual_N: 0.45451404791581673
initial_guess: warm-primal-dual
problem_key: 308c57a37dec4b0a
