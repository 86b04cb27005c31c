problem:
  speed_mps: -0.2
  step_time_s: 0.4
  num_knots: 16
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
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
    warm_start_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 34
solve_time_s: 4.449612005999825
dynamics_time_s: 0.8902517230017111
cost:
  total: 3515.9959926891775
  torque: 3444.540374006217
  posture: 71.4556186829605
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.072742740714012e-06
    stance_foot_height_m: 2.9526386578215824e-06
    rod_closure_m: 2.375258878473119e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.222861980917779e-05
    average_torso_yaw_rad: 4.6113427972830864e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.497745550231119e-10
    touchdown_foot_height_m: 1.4465942332897441e-11
    impact_velocity_xy_mps: 6.044574007990633e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 3.3861802251067274e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 2.5070168163665585e-11
  worst_violation: 7.222861980917779e-05
  forward_simulation:
    pelvis_deviation_m: 0.0002287259851161038
    swing_foot_deviation_m: 0.002377357724382075
    forward_sim_deviation_m: 0.002377357724382075
    integrator_steps: 201
  forward_sim_deviation_m: 0.002377357724382075
  periodicity_residual: 7.709301530489654e-10
  dynamics_residual_N: 2.432014855554449
initial_guess: warm-primal-dual
problem_key: e6add841c8883910
