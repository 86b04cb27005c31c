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
  masses (achilles rod split between its thigh and heel-spring ends by its first moment).
  Total mass is preserved exactly; the rods' and crank's own rotational inertia
  (< 0.005 kg m^2) is dropped.
* Foot crank and plantar rod: the toe motor drives the crank, which closes a four-bar with
  the plantar rod and the foot (MJCF ``connect`` ``<side>-plantar-rod-eq``). The loop is solved
  in closed form at the middle of the toe's range, -85 deg, chosen because no toe angle in
  range is farther from it (55 deg); there the crank sits at -78.76 deg and turns 1.0082 times
  the toe rate. The linkage is nearly a parallelogram (over the toe's range the crank stays
  within 0.9 deg of its offset from the toe at -85 deg), so crank and rod become two point
  masses whose combined first moment turns with the toe: the crank and the rod's crank-end
  share (by its first moment) at the crank pivot on the tarsus, and the rod's foot-end share
  on the toe link, at the point that gives the turning first moment of both at that pose.
* Joint ranges, damping, reflected rotor inertia (rotor inertia and gear ratio), joint-side
  torque limits (gear x motor limit) and joint speed limits (no-load speed / gear). The
  foot crank's damping (1 N m s/rad; not a joint here) is reflected onto the toe joint at the
  same pose, which keeps the power it dissipates: toe damping = toe's + crank's x
  (d crank / d toe)^2 = 1 + 1.0082^2 = 2.0165 N m s/rad.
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


@dataclass
class PlantarLumping:
    """The foot crank and plantar rod of one leg as two point masses, and the crank's rate.

    Points in the link frames (m): ``tarsus_point`` in ``tarsus_<side>``, ``toe_point`` in
    ``toe_<side>``. Angles are MuJoCo hinge values at the representative toe angle.
    """

    toe_deg: float
    crank_deg: float
    rod_deg: float
    crank_rate_ratio: float  # d(crank angle) / d(toe angle) at the representative pose
    crank_damping: float  # N m s/rad, the MJCF foot-crank joint's
    rod_foot_fraction: float  # share of the rod's mass at its foot end (first moment)
    tarsus_mass: float
    tarsus_point: np.ndarray
    toe_mass: float
    toe_point: np.ndarray


def _cross2(a: np.ndarray, b: np.ndarray) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def plantar_lumping(
    bodies: dict[str, Body], connect: tuple[str, str, np.ndarray], side: str
) -> PlantarLumping:
    """Close the plantar four-bar at the middle of the toe range and lump crank and rod.

    All four bodies turn about parallel z axes in the tarsus frame, so the loop is planar:
    the rod pivot ``B`` lies on the circle of the crank radius about the crank pivot ``A``,
    at the rod length from the foot's connect point ``C``; of the two intersections, the
    one whose crank angle is nearer the toe angle (the parallelogram branch). Velocity
    analysis of ``A + AB(crank) + BC(rod) = D + DC(toe)`` gives
    ``d crank / d toe = (DC x BC) / (AB x BC)`` (planar cross products).

    Masses (kg): the crank and the rod's crank-end share at ``A`` on the tarsus; the rod's
    foot-end share on the toe link at ``DC`` plus the turning first moment about ``A`` of the
    crank and that crank-end share, divided by the toe mass, in the toe frame. The first
    moment of both bodies is exact at the pose, and turns with the toe as it would if the
    linkage were a parallelogram.
    """
    crank, rod, foot = (bodies[f"{side}-{p}"] for p in ("foot-crank", "plantar-rod", "foot"))
    assert crank.children == [rod.name] and connect[:2] == (rod.name, foot.name)
    anchor = connect[2]
    for body in (crank, rod, foot):
        assert np.allclose(body.R, np.eye(3)) and _ref_rad(body) == 0.0, body.name
    on_axis = np.allclose(np.cross(rod.com, anchor), 0.0) and rod.com @ anchor > 0
    assert on_axis, "plantar-rod CoM off the segment to its anchor"
    A, b, D = crank.pos, rod.pos, foot.pos  # tarsus, crank and tarsus frames
    d = A + b + anchor - D  # foot's connect point (foot frame): the anchor at qpos0
    lo, hi = (math.radians(v) for v in _vec(foot.joint.get("range"), 2))
    toe = 0.5 * (lo + hi)

    C = D + _rot_z(toe) @ d
    AC = (C - A)[:2]
    radius, length, dist = np.linalg.norm(b[:2]), np.linalg.norm(anchor[:2]), np.linalg.norm(AC)
    along = (radius**2 - length**2 + dist**2) / (2 * dist)
    across = math.sqrt(radius**2 - along**2)
    unit = AC / dist
    normal = np.array([-unit[1], unit[0]])
    best = None
    for sign in (1.0, -1.0):
        AB = along * unit + sign * across * normal
        angle = math.atan2(AB[1], AB[0]) - math.atan2(b[1], b[0])
        gap = abs(math.remainder(angle - toe, 2 * math.pi))
        if best is None or gap < best[0]:
            best = (gap, angle, AB)
    _, crank_angle, AB = best
    R_crank = _rot_z(crank_angle)
    B = A + R_crank @ b
    BC = (C - B)[:2]
    rod_angle = math.atan2(BC[1], BC[0]) - crank_angle - math.atan2(anchor[1], anchor[0])
    closure = A + R_crank @ (b + _rot_z(rod_angle) @ anchor) - C
    assert np.abs(closure).max() < 1e-12, f"plantar four-bar not closed ({closure})"
    ratio = _cross2((C - D)[:2], BC) / _cross2(AB, BC)

    foot_fraction = float(np.linalg.norm(rod.com) / np.linalg.norm(anchor))
    crank_end = rod.mass * (1.0 - foot_fraction)
    toe_mass = rod.mass * foot_fraction
    turning = crank.mass * (R_crank @ crank.com) + crank_end * (B - A)  # first moment about A
    return PlantarLumping(
        toe_deg=math.degrees(toe),
        crank_deg=math.degrees(crank_angle),
        rod_deg=math.degrees(rod_angle),
        crank_rate_ratio=ratio,
        crank_damping=float(crank.joint.get("damping", "0")),
        rod_foot_fraction=foot_fraction,
        tarsus_mass=crank.mass + crank_end,
        tarsus_point=A.copy(),
        toe_mass=toe_mass,
        toe_point=d + _rot_z(toe).T @ turning / toe_mass,
    )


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
    connects = {
        c.get("name"): (c.get("body1"), c.get("body2"), _vec(c.get("anchor")))
        for c in root.find("equality").findall("connect")
    }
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
        plantar = plantar_lumping(bodies, connects[f"{side}-plantar-rod-eq"], side)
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
                    comp.add(plantar.tarsus_mass, plantar.tarsus_point, np.zeros((3, 3)))
                    notes.append(
                        f"+ {child_name} and {1 - plantar.rod_foot_fraction:.4f} of "
                        f"{child.children[0]} at the crank pivot"
                    )
            if agility == "heel-spring":
                comp.add(rod.mass * rod_com_fraction, heel_anchor, np.zeros((3, 3)))
                notes.append(f"+ {rod_com_fraction:.4f} of {rod.name} at its heel end")
            if agility == "foot":
                comp.add(plantar.toe_mass, plantar.toe_point, np.zeros((3, 3)))
                notes.append(
                    f"+ {plantar.rod_foot_fraction:.4f} of {side}-plantar-rod, carrying the "
                    f"crank and rod's turning first moment at toe {plantar.toe_deg:.4g} deg, "
                    f"crank {plantar.crank_deg:.4g} deg"
                )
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
            if agility == "foot":
                damping += plantar.crank_damping * plantar.crank_rate_ratio**2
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
