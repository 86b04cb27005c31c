"""Everything the walking controller reads from the kinematics at one state, as one compiled
function of ``(q, v)``.

The controller needs, at every 1 kHz tick, points, orientations and velocity Jacobians of both
legs, the gravity forces, the centre of mass and the nine virtual outputs with their
Jacobians for either stance. Read through Drake's Python bindings that is some twenty calls
and a few hundred small NumPy operations a tick; here it is one CasADi expression graph of the
plant's own tree (:class:`cassie_model.symbolic.SymbolicCassie`), generated as C, compiled once
by ``gcc`` (cached on disk by the graph's hash, :func:`optimize.exact_nlp.function_set`) and
evaluated into a preallocated buffer. Drake stays the reference: the tests compare every
quantity with the plant's and with :mod:`cassie_model.outputs` at random states.

Frames and units: world frame ``W`` unless named otherwise, metres, radians, ``N`` and
``N m``; Jacobians are with respect to the generalized velocities ``v`` (``nv`` columns).
"""

from __future__ import annotations

import casadi as ca
import numpy as np
from pydrake.multibody.plant import MultibodyPlant

from cassie_model.coordinates import CassieCoordinates
from cassie_model.outputs import swing_side
from cassie_model.parameters import (
    ACHILLES_HEEL_ANCHOR_M,
    ACHILLES_THIGH_ANCHOR_M,
    HEEL_SPRING_STIFFNESS_NM_PER_RAD,
    KNEE_SPRING_STIFFNESS_NM_PER_RAD,
    SIDES,
    TOE_CONTACT_POINTS_M,
)
from cassie_model.symbolic import SymbolicCassie, position_rate
from optimize.exact_nlp import function_set
from optimize.quaternion import roll_pitch_yaw_homogeneous

SPRING_JOINTS = ("knee_joint", "ankle_spring_joint")
"""Spring deflection joints of each leg (compliant variant)."""
FOOT_LOAD_JOINTS = ("knee_joint", "ankle_joint", "ankle_spring_joint")
"""The passive joints of a leg in the foot-load balance: shin spring, tarsus, heel spring."""
FOOT_LOAD_STIFFNESS_NM_PER_RAD = (
    KNEE_SPRING_STIFFNESS_NM_PER_RAD,
    0.0,
    HEEL_SPRING_STIFFNESS_NM_PER_RAD,
)
"""Their stiffnesses (the tarsus has no spring)."""


LEG_FIELDS = ("hip_W", "J_hip", "toe_W", "J_toe", "J_toe_angular", "R_WT", "contact_W",
              "J_contact", "J_rod", "vertical_force_terms_N", "clearance_m")  # fmt: skip
"""Per-leg quantities (:class:`control.state_kinematics.LegState`'s fields)."""
OUTPUT_FIELDS = ("h", "J_v", "hdot", "hdot_rigid", "J_motor")
"""Per-stance output quantities: h0, its velocity Jacobian, its rate, its rigid rate and the
foot-fixed Jacobian (:mod:`control.output_kinematics`)."""


def _leg_fields(nv: int) -> dict[str, tuple[int, ...]]:
    return {
        "hip_W": (3,), "J_hip": (3, nv), "toe_W": (3,), "J_toe": (3, nv),
        "J_toe_angular": (3, nv), "R_WT": (3, 3), "contact_W": (3, 2), "J_contact": (6, nv),
        "J_rod": (nv,), "vertical_force_terms_N": (2,), "clearance_m": (),
    }  # fmt: skip


def _output_fields(nv: int) -> dict[str, tuple[int, ...]]:
    return {"h": (9,), "J_v": (9, nv), "hdot": (9,), "hdot_rigid": (9,), "J_motor": (9, 9)}


def layout(nv: int) -> dict[str, tuple[int, ...]]:
    """Name and shape of every quantity of the function's output vector, in order.

    Per leg ``<side>`` the :data:`LEG_FIELDS` as ``<side>.<field>``; per stance the
    :data:`OUTPUT_FIELDS` as ``outputs_<stance>.<field>``; then the whole-robot terms.
    """
    fields: dict[str, tuple[int, ...]] = {"R_WP": (3, 3)}
    for side in SIDES:
        fields.update({f"{side}.{k}": s for k, s in _leg_fields(nv).items()})
    for stance in SIDES:
        fields.update({f"outputs_{stance}.{k}": s for k, s in _output_fields(nv).items()})
    fields.update({"gravity": (nv,), "com_W": (3,), "com_velocity_W": (3,)})
    return fields


class KinematicsFunction:
    """The compiled kinematics of one float Cassie plant, evaluated into a reused buffer.

    Args:
        plant: a finalized float Cassie plant (either variant; a ground may be registered).
        compiled: generate C and compile it with ``gcc`` (cached on disk); ``False`` runs the
            same graph in CasADi's virtual machine (slower; no compiler needed).
    """

    def __init__(self, plant: MultibodyPlant, *, compiled: bool = True) -> None:
        function, self.fields = _build(plant)
        try:
            (self._function,) = function_set(function, ("value",), compiled=compiled)
        except FileNotFoundError as e:  # no gcc on this machine
            raise RuntimeError(
                f"cannot compile the controller's kinematics ({e}); install gcc or set "
                "WalkingConfig.compiled_kinematics = False"
            ) from e
        self._buffer, self._evaluate = self._function.buffer()
        self._q = np.zeros(plant.num_positions())
        self._v = np.zeros(plant.num_velocities())
        self._result = np.zeros(sum(int(np.prod(s)) for s in self.fields.values()))
        self._buffer.set_arg(0, memoryview(self._q))
        self._buffer.set_arg(1, memoryview(self._v))
        self._buffer.set_res(0, memoryview(self._result))
        self.slices: dict[str, tuple[slice, tuple[int, ...]]] = {}
        start = 0
        for name, shape in self.fields.items():
            size = int(np.prod(shape))
            self.slices[name] = (slice(start, start + size), shape)
            start += size

    def __call__(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """All quantities of :func:`layout` at ``(q, v)``, stacked in one new array; the part
        of a quantity is ``values[part].reshape(shape)`` with ``(part, shape) =
        slices[name]`` (row-major)."""
        return self.evaluate(q, v).copy()

    def evaluate(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """The same as :meth:`__call__` in the function's own result array: the same array
        at every call, overwritten by the next."""
        self._q[:] = q
        self._v[:] = v
        self._evaluate()
        return self._result


def _build(plant: MultibodyPlant) -> tuple[ca.Function, dict[str, tuple[int, ...]]]:
    """The CasADi function ``(q, v) -> all of layout(nv)`` stacked as one dense column."""
    symbolic = SymbolicCassie(plant)
    nq, nv = symbolic.nq, symbolic.nv
    q, v = ca.SX.sym("q", nq), ca.SX.sym("v", nv)
    poses = symbolic.body_poses_W(q)
    qdot = position_rate(q, v)

    def jacobian(expression: ca.SX) -> ca.SX:
        return ca.jacobian(ca.jtimes(expression, q, qdot), v)

    def pose(body: str) -> tuple[ca.SX, ca.SX]:
        return poses[symbolic.body_index(body)]

    values: dict[str, ca.SX] = {"R_WP": pose("pelvis")[0]}
    legs = {}
    toe_points = np.column_stack([np.zeros(3), *TOE_CONTACT_POINTS_M.values()])
    for side in SIDES:
        thigh = symbolic.points_W(q, f"thigh_{side}", np.column_stack(
            [np.zeros(3), ACHILLES_THIGH_ANCHOR_M[side]]), poses)  # fmt: skip
        heel = symbolic.points_W(q, f"heel_spring_{side}", ACHILLES_HEEL_ANCHOR_M[side], poses)
        toe = symbolic.points_W(q, f"toe_{side}", toe_points, poses)
        R_WT = pose(f"toe_{side}")[0]
        # angular velocity of the toe link: vee(dR/dt R^T)
        W = ca.jtimes(ca.reshape(R_WT, 9, 1), q, qdot)
        skew = ca.reshape(W, 3, 3) @ R_WT.T
        omega = ca.vertcat(skew[2, 1], skew[0, 2], skew[1, 0])
        rod = thigh[:, 1] - heel[:, 0]
        contacts = ca.reshape(toe[:, 1:], 6, 1)
        leg = {
            "hip_W": thigh[:, 0], "J_hip": jacobian(thigh[:, 0]), "toe_W": toe[:, 0],
            "J_toe": jacobian(toe[:, 0]), "J_toe_angular": ca.jacobian(omega, v), "R_WT": R_WT,
            "contact_W": toe[:, 1:], "J_contact": jacobian(contacts),
            "J_rod": jacobian(ca.sqrt(ca.dot(rod, rod))).T,
        }  # fmt: skip
        legs[side] = leg
        values.update({f"{side}.{k}": e for k, e in leg.items()})
    names = [plant.get_joint(i).name() for i in plant.GetJointIndices()]
    joint = {n: plant.GetJointByName(n) for n in names}
    coords = CassieCoordinates(plant)
    tarsus = [coords.v_index(f"ankle_joint_{s}") for s in SIDES]
    J_rods = ca.vertcat(*(legs[s]["J_rod"].T for s in SIDES))
    rigid = _rigid_rates(v, spring_velocities(coords), tarsus, J_rods)
    for stance in SIDES:
        h = _outputs(q, stance, legs, values["R_WP"], joint)
        J_v = jacobian(h)
        _, motor, dependent = foot_fixed_columns(coords, stance)
        leg = legs[stance]
        # stance toe link still (6), rods closed (2); springs and stance toe held (not unknowns):
        # A v = 0 with v = [v_dependent; v_motor; 0] gives v_dependent = -A_d^-1 A_m v_motor
        A = ca.vertcat(leg["J_toe_angular"], leg["J_toe"], J_rods)
        N_dependent = -ca.solve(A[:, dependent], A[:, motor])
        outputs = {"h": h, "J_v": J_v, "hdot": J_v @ v, "hdot_rigid": J_v @ rigid,
                   "J_motor": J_v[:, motor] + J_v[:, dependent] @ N_dependent}  # fmt: skip
        values.update({f"outputs_{stance}.{k}": e for k, e in outputs.items()})
    com = symbolic.center_of_mass_W(q)
    J_com = jacobian(com)
    total_mass = sum(mass for mass, _, _ in symbolic.inertia)
    values["gravity"] = total_mass * (J_com.T @ ca.DM(symbolic.gravity_W))
    lowest = {side: ca.fmin(legs[side]["contact_W"][2, 0], legs[side]["contact_W"][2, 1])
              for side in SIDES}  # fmt: skip
    for side in SIDES:
        values[f"{side}.vertical_force_terms_N"] = _vertical_force_terms(
            q, legs[side], values["gravity"], joint, side
        )
        values[f"{side}.clearance_m"] = lowest[side] - lowest[swing_side(side)]
    values["com_W"], values["com_velocity_W"] = com, J_com @ v
    fields = layout(nv)
    # CasADi stores matrices column-major: stack the transposes to read them back row-major
    stacked = ca.vertcat(*(ca.reshape(values[name].T, -1, 1) for name in fields))
    return ca.Function("controller_kinematics", [q, v], [ca.densify(stacked)]), fields


def spring_velocities(coords: CassieCoordinates) -> list[int]:
    """Velocity indices of the leaf-spring deflections (none in the fixed variant)."""
    return [i for i, n in enumerate(coords.velocity_names) if n.rsplit("_", 1)[0] in SPRING_JOINTS]


def foot_fixed_columns(coords: CassieCoordinates, stance: str) -> tuple[list[int], ...]:
    """The columns of the foot-fixed Jacobian for ``stance``: actuator indices (every motor but
    the stance toe), their velocity indices, and the dependent velocities (neither those nor
    held: not a spring deflection, not the stance toe), in ``v`` order."""
    names = coords.velocity_names
    held = {*spring_velocities(coords), coords.v_index(f"toe_{stance}")}
    toe = coords.actuator_names.index(f"toe_{stance}")
    actuators = [i for i in range(len(coords.actuator_names)) if i != toe]
    motor = [coords.v_index(coords.actuator_names[i]) for i in actuators]
    dependent = [i for i in range(len(names)) if i not in held and i not in motor]
    return actuators, motor, dependent


def _vertical_force_terms(q: ca.SX, leg: dict, gravity: ca.SX, joint: dict, side: str) -> ca.SX:
    """``(f0, df/du)``: the foot-load estimate of :class:`control.estimation.FootLoadEstimator`
    is ``f0 + df/du * u_toe`` (N, with the toe motor torque ``u_toe`` in N m).

    The static balance of the leg's shin spring, tarsus, heel spring and toe joints (rows)
    in the four unknowns ground force x and z at the toe joint, moment about the toe axis and
    rod force (columns); it is linear in the toe torque, hence the two terms.
    """
    passive = [joint[f"{name}_{side}"] for name in FOOT_LOAD_JOINTS]
    rows = [j.velocity_start() for j in passive] + [joint[f"toe_{side}"].velocity_start()]
    axis_W = leg["R_WT"] @ ca.DM(joint[f"toe_{side}"].revolute_axis())
    A = ca.horzcat(
        leg["J_toe"][0, rows].T, leg["J_toe"][2, rows].T,
        (axis_W.T @ leg["J_toe_angular"][:, rows]).T, leg["J_rod"][rows],
    )  # fmt: skip
    deflection = [k * q[j.position_start()] for k, j in
                  zip(FOOT_LOAD_STIFFNESS_NM_PER_RAD, passive, strict=True)]  # fmt: skip
    b0 = ca.vertcat(*deflection, 0) - gravity[rows]
    at_zero = ca.solve(A, b0)
    per_torque = ca.solve(A, ca.DM([0.0, 0.0, 0.0, -1.0]))
    return ca.vertcat(at_zero[1], per_torque[1])


def _rigid_rates(v: ca.SX, springs: list[int], tarsus: list[int], J_rod: ca.SX) -> ca.SX:
    """``v`` with zero spring rates and the tarsus rates that keep the rods closed (left,
    then right: the second solve sees the first's tarsus rate, as the rods do not share one)."""
    rigid = [v[i] for i in range(v.size1())]
    for i in springs:
        rigid[i] = 0
    for row, index in enumerate(tarsus):
        rigid[index] = 0
        rigid[index] = -ca.dot(J_rod[row, :].T, ca.vertcat(*rigid)) / J_rod[row, index]
    return ca.vertcat(*rigid)


def _outputs(q: ca.SX, stance: str, legs: dict, R_WP: ca.SX, joint: dict) -> ca.SX:
    """The nine virtual outputs of :mod:`cassie_model.outputs` for ``stance`` (rad, m)."""
    swing = swing_side(stance)
    roll, pitch, yaw = roll_pitch_yaw_homogeneous(
        *(q[i] for i in range(4)), atan2=ca.atan2, asin=ca.asin
    )
    c, s = ca.cos(yaw), ca.sin(yaw)
    R_HW = ca.vertcat(ca.horzcat(c, s, 0), ca.horzcat(-s, c, 0), ca.horzcat(0, 0, 1))
    stance_leg = R_HW @ (legs[stance]["toe_W"] - legs[stance]["hip_W"])
    swing_leg = R_HW @ (legs[swing]["toe_W"] - legs[swing]["hip_W"])
    contact = legs[swing]["contact_W"]
    sole = R_HW @ (contact[:, 0] - contact[:, 1])
    return ca.vertcat(
        roll,
        q[joint[f"hip_yaw_{stance}"].position_start()],
        pitch,
        ca.norm_2(stance_leg),
        ca.atan2(swing_leg[1], -swing_leg[2]),
        q[joint[f"hip_yaw_{swing}"].position_start()],
        ca.atan2(swing_leg[0], -swing_leg[2]),
        ca.norm_2(swing_leg),
        -ca.atan2(sole[2], ca.sqrt(sole[0] * sole[0] + sole[1] * sole[1])),
    )
