"""Test helper: Agility's MuJoCo Cassie read directly, with its own forward kinematics.

Independent of ``tools/generate_cassie_model.py``: it parses the shipped copy of the MJCF and
computes body poses with MuJoCo's conventions (degrees, ``ref`` offsets, ``xyaxes``).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from importlib.resources import files

import numpy as np
from scipy.spatial.transform import Rotation

MJCF_PATH = files("cassie_model") / "reference" / "agility_cassie.xml"


@dataclass
class MjBody:
    name: str
    parent: str | None
    X_PB: np.ndarray  # 4x4 pose in the parent at qpos0
    joint: str | None
    ref_rad: float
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
