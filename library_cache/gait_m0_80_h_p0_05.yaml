problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.0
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
iterations: 18
solve_time_s: 3.3323210920061683
dynamics_time_s: 1.1463270679669222
cost:
  total: 4323.0625978744465
  torque: 4192.716384952342
  posture: 130.34621292210414
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6715987248283604e-06
    stance_foot_height_m: 1.5411860398092947e-06
    rod_closure_m: 2.76161093992755e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1256530447793383e-05
    average_torso_yaw_rad: 4.874266032114938e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.9442479042986598e-11
    touchdown_foot_height_m: 1.958669337831509e-12
    impact_velocity_xy_mps: 1.4581183482853532e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.220446049250313e-16
    unit_quaternion: 1.4210854715202004e-14
  worst_violation: 1.1256530447793383e-05
  forward_simulation:
    pelvis_deviation_m: 1.582967608109872e-05
    swing_foot_deviation_m: 0.00020719383652277696
    forward_sim_deviation_m: 0.00020719383652277696
    integrator_steps: 101
  forward_sim_deviation_m: 0.00020719383652277696
  periodicity_residual: 4.3861819731816354e-08
  dynamics_residual_N: 0.4663548603228449
initial_guess: warm-primal-dual
problem_key: ef5e2ad6c38b4073
