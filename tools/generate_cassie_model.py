"""Write the project's Cassie URDFs and OBJ meshes from Agility Robotics' MuJoCo model.

Developer tool, run once when the model changes; its outputs are committed under
``cassie_model/models`` and ``cassie_model/meshes``. Nothing imports this file.

What it does, from ``agility/cassie.xml`` (degrees, MuJoCo body frames):

* Tree and names follow dairlib (``hip_roll_left`` ... ``toe_left``). Each link frame is the
  Agility body frame at joint angle 0 (MuJoCo's ``ref`` offsets on knee and tarsus folded into
  the joint origin), which is also dairlib's frame for every link but the heel spring, whose
  Agility frame and hinge axis are kept (dairlib's heel-spring axis is tilted by 8 degrees).
* Masses, CoM positions and CoM inertias are Agility's, written unchanged in that frame.
* The achilles rod is not a body: its heel-end anchor is the figure-sheet point (0.11877,
  -0.01, 0) in the heel-spring frame (MuJoCo's own anchor, the rod tip at qpos0, is 2 mm away
  and bends the tarsus up to 0.9 degrees off the 13 deg - knee relation at deep knee bends).
* Bodies without a joint of their own are merged into their parent link as a composite rigid
  body: the knee spring (fixed to the knee output), and the rod and crank masses as point
  masses (achilles rod split between its thigh and heel-spring ends by its first moment;
  foot crank and plantar rod placed on the tarsus at their CoM in Agility's reference pose).
  Total mass is preserved exactly; the rods' own rotational inertia (< 0.005 kg m^2) is dropped.
* Joint ranges, damping, reflected rotor inertia (rotor inertia and gear ratio), joint-side
  torque limits (gear x motor limit) and joint speed limits (no-load speed / gear).
* Two variants: ``compliant`` (shin and heel-spring joints revolute, springs added in code) and
  ``fixed`` (those two joints welded at zero deflection).

Usage (with the project installed, ``pip install -e .``)::

    python tools/generate_cassie_model.py --agility ../shared/cassie-reference/agility
"""

from __future__ import annotations

import argparse
import math
import shutil
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pydrake.math import RollPitchYaw, RotationMatrix

from cassie_model.parameters import (
    ACHILLES_HEEL_ANCHOR_M,
    ACHILLES_ROD_LENGTH_M,
    ACHILLES_THIGH_ANCHOR_M,
    TOE_CONTACT_POINTS_M,
)

REPO = Path(__file__).resolve().parents[1]
MODEL_DIR = REPO / "cassie_model"

# Agility body name (after 'left-'/'right-') -> (dairlib link, dairlib joint or None).
LINKS = {
    "hip-roll": ("yaw", "hip_roll"),
    "hip-yaw": ("hip", "hip_yaw"),
    "hip-pitch": ("thigh", "hip_pitch"),
    "knee": ("knee", "knee"),
    "shin": ("shin", "knee_joint"),
    "tarsus": ("tarsus", "ankle_joint"),
    "heel-spring": ("heel_spring", "ankle_spring_joint"),
    "foot": ("toe", "toe"),
}
SPRING_JOINTS = ("knee_joint", "ankle_spring_joint")
# Motor data per actuated joint: gear ratio, motor-side torque limit (N m), no-load speed (rpm),
# rotor inertia (kg m^2). From the MJCF actuators and armature (armature = rotor * gear^2).
MOTORS = {
    "hip_roll": (25.0, 4.5, 2900.0, 6.1e-5),
    "hip_yaw": (25.0, 4.5, 2900.0, 6.1e-5),
    "hip_pitch": (16.0, 12.2, 1300.0, 3.65e-4),
    "knee": (16.0, 12.2, 1300.0, 3.65e-4),
    "toe": (50.0, 0.9, 5500.0, 4.9e-6),
}
COLOR = "0.9 0.5 0.1 1"


def _vec(text: str | None, n: int = 3) -> np.ndarray:
    return np.zeros(n) if text is None else np.array([float(v) for v in text.split()])


def _rot_xyaxes(text: str | None) -> np.ndarray:
    if text is None:
        return np.eye(3)
    a = _vec(text, 6)
    x = a[:3] / np.linalg.norm(a[:3])
    y = a[3:] - x * x.dot(a[3:])
    y /= np.linalg.norm(y)
    return np.column_stack([x, y, np.cross(x, y)])


def _rot_z(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _rpy(R: np.ndarray) -> tuple[float, float, float]:
    """URDF roll-pitch-yaw (R = Rz(y) Ry(p) Rx(r)) of a rotation matrix, gimbal-safe."""
    rpy = RollPitchYaw(RotationMatrix(R))
    error = np.abs(RotationMatrix(rpy).matrix() - R).max()
    assert error < 1e-9, f"roll-pitch-yaw does not reproduce the rotation ({error:.1e})"
    return tuple(rpy.vector())


def _fmt(values) -> str:
    return " ".join(f"{float(v):.12g}" for v in values)


@dataclass
class Body:
    """One MJCF body: pose in its parent at qpos0, inertia, hinge joint, mesh."""

    name: str
    parent: str | None
    pos: np.ndarray
    R: np.ndarray
    mass: float
    com: np.ndarray
    inertia: np.ndarray  # 3x3 about the CoM, body frame
    joint: ET.Element | None
    mesh: str | None
    children: list[str]


def _parse_bodies(root: ET.Element) -> dict[str, Body]:
    bodies: dict[str, Body] = {}

    def walk(elem: ET.Element, parent: str | None) -> None:
        name = elem.get("name")
        inertial = elem.find("inertial")
        xx, yy, zz, xy, xz, yz = _vec(inertial.get("fullinertia"), 6)
        joint = elem.find("joint")
        geom = next((g for g in elem.findall("geom") if g.get("type") == "mesh"), None)
        bodies[name] = Body(
            name=name,
            parent=parent,
            pos=_vec(elem.get("pos")) if parent else np.zeros(3),
            R=_rot_xyaxes(elem.get("xyaxes")),
            mass=float(inertial.get("mass")),
            com=_vec(inertial.get("pos")),
            inertia=np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]),
            joint=joint if joint is not None and joint.get("type", "hinge") == "hinge" else None,
            mesh=geom.get("mesh") if geom is not None else None,
            children=[c.get("name") for c in elem.findall("body")],
        )
        for child in elem.findall("body"):
            walk(child, name)

    walk(root.find("worldbody").find("body"), None)
    return bodies


def _ref_rad(body: Body) -> float:
    return math.radians(float(body.joint.get("ref", "0"))) if body.joint is not None else 0.0


def _pose_at_zero(body: Body) -> tuple[np.ndarray, np.ndarray]:
    """Pose of the body frame in its parent's frame at joint angle 0 (not MuJoCo's ref)."""
    return body.pos, body.R @ _rot_z(-_ref_rad(body))


@dataclass
class Composite:
    """Mass, CoM and CoM inertia accumulated in one link frame."""

    mass: float = 0.0
    first_moment: np.ndarray | None = None
    inertia_about_origin: np.ndarray | None = None

    def add(self, mass: float, com: np.ndarray, inertia_com: np.ndarray) -> None:
        skew = np.array([[0, -com[2], com[1]], [com[2], 0, -com[0]], [-com[1], com[0], 0]])
        about_origin = inertia_com - mass * skew @ skew
        if self.first_moment is None:
            self.first_moment = np.zeros(3)
            self.inertia_about_origin = np.zeros((3, 3))
        self.mass += mass
        self.first_moment += mass * com
        self.inertia_about_origin += about_origin

    def com(self) -> np.ndarray:
        return self.first_moment / self.mass

    def inertia_com(self) -> np.ndarray:
        c = self.com()
        skew = np.array([[0, -c[2], c[1]], [c[2], 0, -c[0]], [-c[1], c[0], 0]])
        return self.inertia_about_origin + self.mass * skew @ skew


def _side_name(body_name: str) -> tuple[str, str]:
    side, _, rest = body_name.partition("-")
    return side, rest


def _mesh_files(root: ET.Element) -> dict[str, tuple[str, np.ndarray]]:
    meshes = {}
    for m in root.find("asset").findall("mesh"):
        meshes[m.get("name")] = (m.get("file"), _vec(m.get("scale", "1 1 1")))
    return meshes


def _read_stl(path: Path) -> tuple[np.ndarray, np.ndarray]:
    data = path.read_bytes()
    count = int(np.frombuffer(data, dtype="<u4", count=1, offset=80)[0])
    record = np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    tris = np.frombuffer(data, dtype=record, count=count, offset=84)["v"].reshape(-1, 3)
    vertices, faces = np.unique(np.round(tris.astype(float), 6), axis=0, return_inverse=True)
    return vertices, faces.reshape(-1, 3)


def _write_obj(path: Path, vertices: np.ndarray, faces: np.ndarray, notice: str) -> None:
    lines = [f"# {line}" for line in notice.splitlines()]
    lines += [f"v {x:.6g} {y:.6g} {z:.6g}" for x, y, z in vertices]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces]
    path.write_text("\n".join(lines) + "\n")


def _convert_meshes(root: ET.Element, stl_dir: Path, out_dir: Path) -> dict[str, str]:
    out_dir.mkdir(parents=True, exist_ok=True)
    notice = "Converted from Agility Robotics' Cassie STL meshes (c) 2018 Dynamic Robotics Lab."
    obj_names = {}
    for mesh_name, (stl_file, scale) in _mesh_files(root).items():
        vertices, faces = _read_stl(stl_dir / stl_file)
        vertices = vertices * scale
        if np.prod(scale) < 0:
            faces = faces[:, ::-1]  # a mirror flips the winding; keep outward normals
        obj = f"{mesh_name}.obj"
        _write_obj(out_dir / obj, vertices, faces, notice)
        obj_names[mesh_name] = obj
    return obj_names


def build_urdf(root: ET.Element, obj_names: dict[str, str], *, variant: str) -> str:
    """Return the URDF text of one variant."""
    bodies = _parse_bodies(root)
    links: list[str] = []
    joints: list[str] = []
    transmissions: list[str] = []

    def visual(mesh: str, pos: np.ndarray | None = None, R: np.ndarray | None = None) -> str:
        pos = np.zeros(3) if pos is None else pos
        R = np.eye(3) if R is None else R
        return (
            f'    <visual>\n      <origin xyz="{_fmt(pos)}" rpy="{_fmt(_rpy(R))}"/>\n'
            f'      <geometry><mesh filename="../meshes/{obj_names[mesh]}"/>'
            f"</geometry>\n"
            f'      <material name="cassie_orange"><color rgba="{COLOR}"/></material>\n'
            f"    </visual>\n"
        )

    def link_xml(name: str, comp: Composite, visuals: str, extra: str = "", note: str = "") -> str:
        I = comp.inertia_com()  # noqa: E741
        return (
            f'  <link name="{name}">\n'
            + (f"    <!-- {note} -->\n" if note else "")
            + f'    <inertial>\n      <origin xyz="{_fmt(comp.com())}" rpy="0 0 0"/>\n'
            f'      <mass value="{comp.mass:.12g}"/>\n'
            f'      <inertia ixx="{I[0, 0]:.12g}" ixy="{I[0, 1]:.12g}" ixz="{I[0, 2]:.12g}" '
            f'iyy="{I[1, 1]:.12g}" iyz="{I[1, 2]:.12g}" izz="{I[2, 2]:.12g}"/>\n'
            f"    </inertial>\n{visuals}{extra}  </link>\n"
        )

    pelvis = bodies["cassie-pelvis"]
    comp = Composite()
    comp.add(pelvis.mass, pelvis.com, pelvis.inertia)
    links.append(link_xml("pelvis", comp, visual("cassie-pelvis")))

    for side in ("left", "right"):
        rod = bodies[f"{side}-achilles-rod"]
        rod_com_fraction = rod.com[0] / ACHILLES_ROD_LENGTH_M
        heel_anchor = ACHILLES_HEEL_ANCHOR_M[side]
        thigh_anchor = ACHILLES_THIGH_ANCHOR_M[side]
        assert np.allclose(thigh_anchor, rod.pos), "rod origin moved in the MJCF"
        for agility, (link, joint) in LINKS.items():
            body = bodies[f"{side}-{agility}"]
            name = f"{link}_{side}"
            comp = Composite()
            comp.add(body.mass, body.com, body.inertia)
            visuals = visual(body.mesh)
            notes = [f"Agility {body.name}"]
            for child_name in body.children:
                child = bodies[child_name]
                _, child_part = _side_name(child_name)
                if child_part in LINKS:
                    continue
                if child_part == "knee-spring":  # rigidly fixed to the knee output
                    comp.add(
                        child.mass,
                        child.pos + child.R @ child.com,
                        child.R @ child.inertia @ child.R.T,
                    )
                    visuals += visual(child.mesh, child.pos, child.R)
                    notes.append(f"+ {child_name} (rigid)")
                elif child_part == "achilles-rod":
                    comp.add(rod.mass * (1 - rod_com_fraction), thigh_anchor, np.zeros((3, 3)))
                    notes.append(f"+ {1 - rod_com_fraction:.4f} of {child_name} at its thigh end")
                elif child_part == "foot-crank":
                    comp.add(child.mass, child.pos + child.R @ child.com, np.zeros((3, 3)))
                    plantar = bodies[child.children[0]]
                    p_plantar = child.pos + child.R @ (plantar.pos + plantar.R @ plantar.com)
                    comp.add(plantar.mass, p_plantar, np.zeros((3, 3)))
                    notes.append(f"+ {child_name} and {plantar.name} as point masses")
            if agility == "heel-spring":
                comp.add(rod.mass * rod_com_fraction, heel_anchor, np.zeros((3, 3)))
                notes.append(f"+ {rod_com_fraction:.4f} of {rod.name} at its heel end")
            extra = ""
            if agility == "foot":
                for point_name, xyz in TOE_CONTACT_POINTS_M.items():
                    extra += (
                        f'    <collision name="{point_name}_{side}">\n'
                        f'      <origin xyz="{_fmt(xyz)}" rpy="0 0 0"/>\n'
                        f'      <geometry><sphere radius="0"/></geometry>\n    </collision>\n'
                    )
            links.append(link_xml(name, comp, visuals, extra, "; ".join(notes)))

            parent_link = "pelvis" if body.parent == "cassie-pelvis" else None
            if parent_link is None:
                parent_agility = _side_name(body.parent)[1]
                parent_link = f"{LINKS[parent_agility][0]}_{side}"
            pos, R = _pose_at_zero(body)
            origin = f'    <origin xyz="{_fmt(pos)}" rpy="{_fmt(_rpy(R))}"/>\n'
            head = f'    <parent link="{parent_link}"/>\n    <child link="{name}"/>\n'
            jname = f"{joint}_{side}"
            if variant == "fixed" and joint in SPRING_JOINTS:
                joints.append(f'  <joint name="{jname}" type="fixed">\n{origin}{head}  </joint>\n')
                continue
            jel = body.joint
            damping = float(jel.get("damping", "0"))
            limit = ""
            if jel.get("limited", "true") == "true" and jel.get("range"):
                lo, hi = (math.radians(v) for v in _vec(jel.get("range"), 2))
                limit = f'lower="{lo:.12g}" upper="{hi:.12g}"'
            if joint in MOTORS:
                gear, motor_limit, rpm, rotor = MOTORS[joint]
                effort = gear * motor_limit
                speed = rpm * 2 * math.pi / 60 / gear
                limit += f' effort="{effort:.12g}" velocity="{speed:.12g}"'
                transmissions.append(
                    f'  <transmission name="{jname}_transmission">\n'
                    f"    <type>transmission_interface/SimpleTransmission</type>\n"
                    f'    <joint name="{jname}"/>\n'
                    f'    <actuator name="{jname}_motor">\n'
                    f'      <drake:rotor_inertia value="{rotor:.12g}"/>\n'
                    f'      <drake:gear_ratio value="{gear:.12g}"/>\n'
                    f"    </actuator>\n  </transmission>\n"
                )
            jtype = "revolute" if limit and "lower" in limit else "continuous"
            limit_xml = f"    <limit {limit}/>\n" if limit else ""
            joints.append(
                f'  <joint name="{jname}" type="{jtype}">\n{origin}{head}'
                f'    <axis xyz="0 0 1"/>\n{limit_xml}'
                f'    <dynamics damping="{damping:.12g}"/>\n  </joint>\n'
            )

    header = (
        '<?xml version="1.0"?>\n'
        "<!-- Cassie, gaitlib's model (variant: "
        f"{variant}). Generated by tools/generate_cassie_model.py from Agility Robotics'\n"
        "     MuJoCo model (c) 2018 Dynamic Robotics Laboratory, ISC licence: see\n"
        "     cassie_model/NOTICE. Tree and names after dairlib (MIT). Do not edit by hand. -->\n"
        '<robot name="cassie" xmlns:drake="http://drake.mit.edu">\n'
    )
    return header + "".join(links) + "".join(joints) + "".join(transmissions) + "</robot>\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--agility", type=Path, required=True, help="folder with cassie.xml")
    args = parser.parse_args()
    root = ET.parse(args.agility / "cassie.xml").getroot()
    obj_names = _convert_meshes(root, args.agility / "cassie-stl-meshes", MODEL_DIR / "meshes")
    (MODEL_DIR / "models").mkdir(exist_ok=True)
    for variant in ("compliant", "fixed"):
        text = build_urdf(root, obj_names, variant=variant)
        (MODEL_DIR / "models" / f"cassie_{variant}.urdf").write_text(text)
    reference = MODEL_DIR / "reference"
    reference.mkdir(exist_ok=True)
    shutil.copy(args.agility / "cassie.xml", reference / "agility_cassie.xml")


if __name__ == "__main__":
    main()
