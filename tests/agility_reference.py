"""Test helper: Agility's MuJoCo Cassie read directly, with its own forward kinematics.

Independent of ``tools/generate_cassie_model.py``: it parses the shipped copy of the MJCF and
computes body poses with MuJoCo's conventions (degrees, ``ref`` offsets, ``xyaxes``), closes
the plantar four-bar numerically and gives the whole-body centre of mass with loops closed.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from importlib.resources import files

import numpy as np
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

MJCF_PATH = files("cassie_model") / "reference" / "agility_cassie.xml"


@dataclass
class MjBody:
    name: str
    parent: str | None
    X_PB: np.ndarray  # 4x4 pose in the parent at qpos0
    joint: str | None
    ref_rad: float
    damping: float  # of its hinge (N m s/rad); 0 without one
    mass: float
    com: np.ndarray
    inertia: np.ndarray


def _frame(elem) -> np.ndarray:
    X = np.eye(4)
    X[:3, 3] = [float(v) for v in elem.get("pos", "0 0 0").split()]
    if elem.get("xyaxes"):
        a = np.array([float(v) for v in elem.get("xyaxes").split()])
        x = a[:3] / np.linalg.norm(a[:3])
        y = a[3:] - x * (x @ a[3:])
        y /= np.linalg.norm(y)
        X[:3, :3] = np.column_stack([x, y, np.cross(x, y)])
    return X


def load_bodies() -> dict[str, MjBody]:
    root = ET.fromstring(MJCF_PATH.read_text())
    bodies: dict[str, MjBody] = {}

    def walk(elem, parent):
        inertial = elem.find("inertial")
        xx, yy, zz, xy, xz, yz = (float(v) for v in inertial.get("fullinertia").split())
        joint = elem.find("joint")
        hinge = joint is not None and joint.get("type", "hinge") == "hinge" and joint.get("name")
        bodies[elem.get("name")] = MjBody(
            name=elem.get("name"),
            parent=parent,
            X_PB=_frame(elem) if parent else np.eye(4),
            joint=joint.get("name") if hinge else None,
            ref_rad=np.deg2rad(float(joint.get("ref", "0"))) if hinge else 0.0,
            damping=float(joint.get("damping", "0")) if hinge else 0.0,
            mass=float(inertial.get("mass")),
            com=np.array([float(v) for v in inertial.get("pos").split()]),
            inertia=np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]),
        )
        for child in elem.findall("body"):
            walk(child, elem.get("name"))

    walk(root.find("worldbody").find("body"), None)
    return bodies


def forward_kinematics(bodies: dict[str, MjBody], qpos: dict[str, float]) -> dict[str, np.ndarray]:
    """World poses (4x4) of every body with the pelvis at the origin; hinge angles in rad."""
    poses: dict[str, np.ndarray] = {}

    def pose(name):
        if name not in poses:
            b = bodies[name]
            X = np.eye(4) if b.parent is None else pose(b.parent) @ b.X_PB
            if b.joint:
                R = np.eye(4)
                R[:3, :3] = Rotation.from_rotvec(
                    [0, 0, qpos.get(b.joint, b.ref_rad) - b.ref_rad]
                ).as_matrix()
                X = X @ R
            poses[name] = X
        return poses[name]

    for n in bodies:
        pose(n)
    return poses


def _rot_z(angle: float) -> np.ndarray:
    X = np.eye(4)
    X[:3, :3] = Rotation.from_rotvec([0.0, 0.0, angle]).as_matrix()
    return X


def connect_anchors() -> dict[str, tuple[str, str, np.ndarray]]:
    """MJCF ``connect`` equalities: name -> (body1, body2, anchor in body1's frame, m)."""
    root = ET.fromstring(MJCF_PATH.read_text())
    return {
        c.get("name"): (
            c.get("body1"),
            c.get("body2"),
            np.array([float(v) for v in c.get("anchor").split()]),
        )
        for c in root.find("equality").findall("connect")
    }


def connect_point_on_body2(bodies: dict[str, MjBody], name: str) -> np.ndarray:
    """The body2 point (m, body2 frame) of a ``connect``: where body1's anchor is at qpos0.

    That is MuJoCo's rule: the constraint holds in the reference configuration.
    """
    body1, body2, anchor = connect_anchors()[name]
    poses = forward_kinematics(bodies, {})
    return (np.linalg.inv(poses[body2]) @ poses[body1] @ np.append(anchor, 1.0))[:3]


def plantar_closure_rad(bodies: dict[str, MjBody], side: str, toe_rad: float) -> np.ndarray:
    """Foot-crank and plantar-rod hinge angles (rad) that close the plantar four-bar.

    Solves the ``<side>-plantar-rod-eq`` connect (the rod's anchor on the foot's point) by
    least squares in the tarsus frame at the given foot (toe) angle, on the branch where the
    crank turns with the toe (crank near the toe angle, rod near its negative).
    """
    crank, rod, foot = (bodies[f"{side}-{p}"] for p in ("foot-crank", "plantar-rod", "foot"))
    _, _, anchor = connect_anchors()[f"{side}-plantar-rod-eq"]
    point = np.append(connect_point_on_body2(bodies, f"{side}-plantar-rod-eq"), 1.0)
    target = (foot.X_PB @ _rot_z(toe_rad) @ point)[:3]

    def residual(x):
        X = crank.X_PB @ _rot_z(x[0]) @ rod.X_PB @ _rot_z(x[1])
        return (X @ np.append(anchor, 1.0))[:3] - target

    fit = least_squares(residual, [toe_rad, -toe_rad], xtol=1e-15, ftol=1e-15, gtol=1e-15)
    assert np.abs(residual(fit.x)).max() < 1e-12, "plantar four-bar did not close"
    assert abs(fit.x[0] - toe_rad) < 0.5, "plantar four-bar closed on the crossed branch"
    return fit.x


def center_of_mass_W(
    bodies: dict[str, MjBody], qpos: dict[str, float], X_WP: np.ndarray | None = None
) -> np.ndarray:
    """Whole-body CoM (m, world) of the MJCF with its loops closed, pelvis pose ``X_WP``.

    ``qpos`` gives every hinge but the foot cranks and plantar rods (rad, MuJoCo's values);
    those follow from the foot angles by :func:`plantar_closure_rad`. Each achilles rod (a
    ball joint, CoM on its axis) points from its thigh end at its heel-spring connect point.
    """
    qpos = dict(qpos)
    for side in ("left", "right"):
        crank, rod = plantar_closure_rad(bodies, side, qpos[f"{side}-foot"])
        qpos[f"{side}-foot-crank"], qpos[f"{side}-plantar-rod"] = crank, rod
    poses = forward_kinematics(bodies, qpos)
    X_WP = np.eye(4) if X_WP is None else X_WP
    moment = np.zeros(3)
    for name, body in bodies.items():
        X = X_WP @ poses[name]
        if name.endswith("achilles-rod"):
            side = name.partition("-")[0]
            heel = connect_point_on_body2(bodies, f"{side}-achilles-rod-eq")
            tip = X_WP @ poses[f"{side}-heel-spring"] @ np.append(heel, 1.0)
            axis = tip[:3] - X[:3, 3]
            com = X[:3, 3] + body.com[0] * axis / np.linalg.norm(axis)
        else:
            com = (X @ np.append(body.com, 1.0))[:3]
        moment += body.mass * com
    return moment / sum(b.mass for b in bodies.values())
