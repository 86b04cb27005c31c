"""Initial guesses for the step transcription.

``standing_guess``: inverse kinematics from the standing pose at every knot, with the stance
foot flat at the origin, the swing foot moving from one step behind to one step ahead (and
from one step height below to one above) on a half-sine of the clearance height, the pelvis
level and moving at the target speed; rates by finite differences, forces carrying the weight
on the stance foot.
"""

from __future__ import annotations

import numpy as np
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.solvers import Solve

from cassie_model.builder import ModelError
from cassie_model.contact import POINT_ROWS
from cassie_model.parameters import (
    SIDES,
    TOE_CONTACT_POINTS_M,
)
from cassie_model.standing import add_rod_closure, solve_standing_pose
from optimize.dircon import StepTranscription

GUESS_CLEARANCE_MARGIN_M = 0.03


def _foot_ik(tr: StepTranscription, q_seed, stance_mid_xy, swing_mid_xyz, pelvis_xy):
    m = tr.model
    plant = m.plant
    ik = InverseKinematics(plant, with_joint_limits=True)
    prog, q = ik.prog(), ik.q()
    world = plant.world_frame()
    prog.AddBoundingBoxConstraint([1, 0, 0, 0], [1, 0, 0, 0], q[:4])
    prog.AddBoundingBoxConstraint(pelvis_xy, pelvis_xy, q[4:6])
    midpoint = np.mean(list(TOE_CONTACT_POINTS_M.values()), axis=0)
    targets = {m.stance: (*stance_mid_xy, 0.0), m.swing: tuple(swing_mid_xyz)}
    for side in SIDES:
        toe = plant.GetFrameByName(f"toe_{side}")
        x, y, z = targets[side]
        ik.AddPositionConstraint(toe, midpoint, world, [x, y, z], [x, y, z])
        for point in TOE_CONTACT_POINTS_M.values():  # sole level and along x
            ik.AddPositionConstraint(toe, point, world, [-np.inf, y, z], [np.inf, y, z])
        add_rod_closure(ik, plant, side)
    prog.AddQuadraticErrorCost(np.eye(len(q)) * 1e-2, q_seed, q)
    prog.SetInitialGuess(q, q_seed)
    result = Solve(prog)
    if not result.is_success():
        raise ModelError(f"no initial-guess pose for swing foot at {np.round(swing_mid_xyz, 3)}")
    return result.GetSolution(q)


def _least_squares_forces(tr: StepTranscription, q, v, a):
    """Motor torques and stance forces that best explain (q, v, a), stance toe passive."""
    m = tr.model
    toe = m.coords.actuator_names.index(f"toe_{m.stance}")
    active = [i for i in range(m.nu) if i != toe]
    us, lams = [], []
    for k in range(len(q)):
        plant, context, _ = m.bind(q[k], v[k])
        _, J, _ = m.mode(m.stance, False).evaluate(context)
        tau = m.inverse_dynamics(plant, context, False, a[k])
        A = np.hstack([m.B[:, active], J.T])
        x = np.linalg.lstsq(A, tau, rcond=None)[0]
        u = np.zeros(m.nu)
        u[active] = np.clip(x[: len(active)], -tr.torque_limits[active], tr.torque_limits[active])
        us.append(u)
        lams.append(x[len(active) :])
    return np.array(us), np.array(lams)


def standing_guess(tr: StepTranscription) -> np.ndarray:
    """A full decision-variable vector for ``tr.prog`` (see module docstring)."""
    p, m, V, N, times = tr.problem, tr.model, tr.vars, tr.N, tr.times
    plant, coords = m.plant, m.coords
    step = p.speed_mps * p.step_time_s
    width = p.stance_width_m
    lateral = {"left": width / 2, "right": -width / 2}
    standing = solve_standing_pose(knee_rad=-1.2, stance_width_m=width, plant=plant)
    q_seed = standing.q.copy()
    qs = []
    for t in times:
        s = t / p.step_time_s
        # from the tread one step height below to the one above, over the higher one
        rise = p.lift_off_m + (p.step_height_m - p.lift_off_m) * s
        lift = (p.swing_clearance_m + GUESS_CLEARANCE_MARGIN_M
                + max(abs(p.step_height_m), abs(p.lift_off_m)))  # fmt: skip
        swing = [-step + 2 * step * s, lateral[m.swing], rise + lift * np.sin(np.pi * s)]
        pelvis = [-step / 2 + step * s, 0.0]
        q_seed = _foot_ik(tr, q_seed, (0.0, lateral[m.stance]), swing, pelvis)
        qs.append(q_seed)
    q = np.array(qs)
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q[0])
    front = m.mode(m.stance, False).kin.contact_points_W(context, m.stance)[0, 0]
    q[:, coords.q_index("pelvis_x")] -= front  # the stance front toe point at x = 0
    qdot = np.gradient(q, times, axis=0)
    v = np.empty((N, m.nv))
    for k in range(N):
        plant.SetPositions(context, q[k])
        v[k] = plant.MapQDotToVelocity(context, qdot[k])
    a = np.gradient(v, times, axis=0)
    u, lam = _least_squares_forces(tr, q, v, a)
    guess = np.zeros(tr.prog.num_vars())

    def put(variables, values):
        tr.prog.SetDecisionVariableValueInVector(variables, values, guess)

    put(V.q, q)
    put(V.v, v)
    put(V.a, tr.to_decision("a", a))
    put(V.u, tr.to_decision("u", u))
    put(V.lam, tr.to_decision("lam", lam))
    # interior nodes: between their knots, linearly
    j = np.array([j for j, _ in tr.node_phases])
    phase = np.array([s for _, s in tr.node_phases])[:, None]

    def between(x):
        return (1 - phase) * x[j] + phase * x[j + 1]

    qc = between(q)
    qc[:, :4] /= np.linalg.norm(qc[:, :4], axis=1, keepdims=True)
    put(V.qc, qc)
    put(V.vc, between(v))
    if len(V.vhat):
        put(V.vhat, between(v))
    if len(V.uc):
        put(V.uc, tr.to_decision("uc", between(u)))
    put(V.ac, tr.to_decision("ac", between(a)))
    put(V.lamc, tr.to_decision("lamc", between(lam)))
    if len(V.qp):
        put(V.qp, tr.task_configurations(q, v, a))
    plant.SetPositions(context, q[0])
    points = m.mode(m.stance, False).kin.contact_points_W(context, m.stance)
    put(V.p_stance, points.T.reshape(-1)[POINT_ROWS])
    put(V.v_post, coords.mirror_v(v[0]))
    return guess
