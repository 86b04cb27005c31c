"""Named access to Cassie's generalized coordinates and the left/right mirror map.

Positions are ``[pelvis quaternion (w, x, y, z), pelvis xyz (world, m), joints (rad)]``;
velocities are ``[pelvis angular velocity (world, rad/s), pelvis velocity (world, m/s),
joint rates (rad/s)]``, as Drake's quaternion floating joint orders them. Joint names are
dairlib's without Drake's suffix, e.g. ``"knee_left"``; base names are ``"pelvis_qw"``,
``"pelvis_x"``, ``"pelvis_wx"``, ``"pelvis_vx"`` and so on.

The mirror map reflects the robot through the pelvis's sagittal (x-z) plane of the world:
left and right legs swap, lateral positions and the roll and yaw of every body change sign.
Motor torques mirror as the joints they drive: left and right motors swap, and the hip roll
and hip yaw torques change sign (:func:`actuator_mirror`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from pydrake.multibody.plant import MultibodyPlant

from cassie_model.parameters import SIDES

# Joints whose angle changes sign under the mirror (their axes are mirrored with the leg).
_MIRROR_NEGATED_JOINTS = ("hip_roll", "hip_yaw")
_BASE_Q_SIGN = {"pelvis_qw": 1, "pelvis_qx": -1, "pelvis_qy": 1, "pelvis_qz": -1,
                "pelvis_x": 1, "pelvis_y": -1, "pelvis_z": 1}  # fmt: skip
_BASE_V_SIGN = {"pelvis_wx": -1, "pelvis_wy": 1, "pelvis_wz": -1,
                "pelvis_vx": 1, "pelvis_vy": -1, "pelvis_vz": 1}  # fmt: skip


def pelvis_yaw_rad(q: np.ndarray) -> float:
    """Heading of the pelvis: yaw of its quaternion ``q[:4]`` about world z (rad, in
    (-pi, pi], counter-clockwise positive).

    >>> round(pelvis_yaw_rad(np.array([np.cos(0.3), 0.0, 0.0, np.sin(0.3)])), 12)
    0.6
    """
    return quaternion_yaw_rad(*np.asarray(q[:4], dtype=float).tolist())


def quaternion_yaw_rad(w: float, x: float, y: float, z: float) -> float:
    """:func:`pelvis_yaw_rad` of the quaternion ``(w, x, y, z)`` on floats.

    >>> quaternion_yaw_rad(1.0, 0.0, 0.0, 0.0)
    0.0
    """
    return math.atan2(2 * (w * z + x * y), w * w + x * x - y * y - z * z)


def heading_rotation(yaw_rad) -> np.ndarray:
    """``R_HW`` (2 x 2): world x-y components to the heading frame of ``yaw_rad`` (x forward,
    y left). Works on floats and AutoDiffXd.

    >>> heading_rotation(np.pi / 2).round(12).tolist()
    [[0.0, 1.0], [-1.0, 0.0]]
    """
    c, s = np.cos(yaw_rad), np.sin(yaw_rad)
    return np.array([[c, s], [-s, c]])


def to_heading(yaw_rad: float, x_W: float, y_W: float) -> tuple[float, float]:
    """``heading_rotation(yaw_rad) @ (x_W, y_W)`` on floats (for code run at every control
    tick, where a 2 x 2 NumPy product costs more than the arithmetic).

    >>> yaw, xy = 0.7, np.array([0.3, -1.2])
    >>> np.allclose(to_heading(yaw, *xy), heading_rotation(yaw) @ xy)
    True
    """
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    return c * x_W + s * y_W, c * y_W - s * x_W


def _strip(name: str) -> str:
    for suffix in ("_q", "_w"):
        if name.endswith(suffix) and not name.startswith("pelvis_"):
            return name[: -len(suffix)]
    return name


def _other_side(name: str) -> str:
    for side, other in zip(SIDES, SIDES[::-1], strict=True):
        if name.endswith(f"_{side}"):
            return name[: -len(side)] + other
    return name


def actuator_mirror(names: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
    """Permutation and signs that mirror a motor-torque vector left to right.

    The mirrored torques are ``u[perm] * sign``: left and right motors swap, and the hip
    roll and hip yaw torques change sign (as their joints' angles do in
    :meth:`CassieCoordinates.mirror_q`).

    Args:
        names: actuator names without the ``_motor`` suffix, e.g. ``"hip_roll_left"``.

    >>> perm, sign = actuator_mirror(["hip_roll_left", "knee_left", "hip_roll_right",
    ...                               "knee_right"])
    >>> perm.tolist(), sign.tolist()
    ([2, 3, 0, 1], [-1.0, 1.0, -1.0, 1.0])
    """
    index = {n: i for i, n in enumerate(names)}
    perm = np.empty(len(names), dtype=int)
    sign = np.ones(len(names))
    for i, name in enumerate(names):
        perm[i] = index[_other_side(name)]
        if name.rsplit("_", 1)[0] in _MIRROR_NEGATED_JOINTS:
            sign[i] = -1.0
    return perm, sign


class CassieCoordinates:
    """Index maps and the mirror map of one Cassie plant (either variant).

    Args:
        plant: a finalized plant holding Cassie only.
    """

    def __init__(self, plant: MultibodyPlant) -> None:
        self.position_names = [_strip(n) for n in plant.GetPositionNames(False)]
        self.velocity_names = [_strip(n) for n in plant.GetVelocityNames(False)]
        self.actuator_names = [n.removesuffix("_motor") for n in plant.GetActuatorNames(False)]
        self._q_index = {n: i for i, n in enumerate(self.position_names)}
        self._v_index = {n: i for i, n in enumerate(self.velocity_names)}
        self.q_mirror_perm, self.q_mirror_sign = self._mirror(self.position_names, _BASE_Q_SIGN)
        self.v_mirror_perm, self.v_mirror_sign = self._mirror(self.velocity_names, _BASE_V_SIGN)
        self.u_mirror_perm, self.u_mirror_sign = actuator_mirror(self.actuator_names)

    @property
    def num_positions(self) -> int:
        return len(self.position_names)

    @property
    def num_velocities(self) -> int:
        return len(self.velocity_names)

    def q_index(self, name: str) -> int:
        """Index of a position coordinate by name (``KeyError`` names the bad name)."""
        try:
            return self._q_index[name]
        except KeyError:
            raise KeyError(f"no position coordinate {name!r}") from None

    def v_index(self, name: str) -> int:
        """Index of a velocity coordinate by joint name (``"knee_left"``) or base name."""
        try:
            return self._v_index[name]
        except KeyError:
            raise KeyError(f"no velocity coordinate {name!r}") from None

    def joint_positions(self, q: np.ndarray) -> dict[str, float]:
        """The joint angles (rad) of ``q`` by joint name, base excluded."""
        return {n: q[i] for n, i in self._q_index.items() if not n.startswith("pelvis_")}

    def transfer(self, q_other: np.ndarray, other: CassieCoordinates) -> np.ndarray:
        """Positions of this model from those of another variant, matched by name.

        Coordinates the other model lacks (spring deflections) are set to rest, 0 rad.
        """
        q = np.zeros(self.num_positions)
        for name, value in zip(other.position_names, q_other, strict=True):
            q[self.q_index(name)] = value
        return q

    def mirror_q(self, q: np.ndarray) -> np.ndarray:
        """Mirror image of a position vector (works on float and AutoDiffXd arrays)."""
        return q[self.q_mirror_perm] * self.q_mirror_sign

    def mirror_v(self, v: np.ndarray) -> np.ndarray:
        """Mirror image of a velocity vector (works on float and AutoDiffXd arrays)."""
        return v[self.v_mirror_perm] * self.v_mirror_sign

    def mirror_u(self, u: np.ndarray) -> np.ndarray:
        """Mirror image of a motor-torque vector, or of rows of them (last axis: actuators)."""
        return u[..., self.u_mirror_perm] * self.u_mirror_sign

    @staticmethod
    def _mirror(names: list[str], base_sign: dict[str, int]) -> tuple[np.ndarray, np.ndarray]:
        index = {n: i for i, n in enumerate(names)}
        perm = np.empty(len(names), dtype=int)
        sign = np.ones(len(names))
        for i, name in enumerate(names):
            if name in base_sign:
                perm[i], sign[i] = i, base_sign[name]
                continue
            perm[i] = index[_other_side(name)]
            if name.rsplit("_", 1)[0] in _MIRROR_NEGATED_JOINTS:
                sign[i] = -1.0
        return perm, sign
