"""Everything the walking controller reads from the leg kinematics at one state, in one pass.

:class:`StateKinematics` evaluates the plant's compiled kinematics
(:mod:`control.kinematics_function`) once per control tick: the points and Jacobians that the
outputs (:mod:`control.output_kinematics`), the foot-load estimate (:mod:`control.estimation`)
and the centre-of-mass state (:mod:`control.touchdown_prediction`) are computed from, and the
outputs themselves. Every quantity is in the world frame ``W``; Jacobians are with respect to
the generalized velocities ``v``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from scipy.linalg import lapack

from cassie_model.parameters import SIDES
from control.kinematics_function import LEG_FIELDS, OUTPUT_FIELDS, KinematicsFunction


def solve(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """``A^-1 B`` for a small square ``A`` (LAPACK ``dgesv`` without NumPy's per-call checks).

    Raises:
        numpy.linalg.LinAlgError: ``A`` is singular.

    >>> solve(np.array([[2.0, 0.0], [0.0, 4.0]]), np.array([2.0, 2.0])).tolist()
    [1.0, 0.5]
    """
    _, _, x, info = lapack.dgesv(A, B)
    if info != 0:
        raise np.linalg.LinAlgError(f"singular matrix (LAPACK dgesv info {info})")
    return x


class _Views:
    """Named parts of one array, each made a view (``values[part].reshape(shape)``) when first
    read and kept: a tick reads a few of the many quantities the compiled kinematics gives."""

    def __init__(self, values: np.ndarray, parts: dict[str, tuple[slice, tuple[int, ...]]]):
        self._values, self._parts = values, parts

    def __getattr__(self, name: str) -> np.ndarray:
        try:
            part, shape = self._parts[name]
        except KeyError:
            raise AttributeError(name) from None
        view = self.__dict__[name] = self._values[part].reshape(shape)
        return view


class LegState(_Views):
    """One leg's points and Jacobians (world frame, ``nv`` columns), as views of a snapshot.

    Attributes:
        hip_W: hip-pitch joint (origin of ``thigh_<side>``) (m).
        J_hip: its translational Jacobian (3 x nv).
        toe_W: toe joint (origin of ``toe_<side>``) (m).
        J_toe: its translational Jacobian (3 x nv).
        J_toe_angular: the toe link's angular-velocity Jacobian (3 x nv).
        R_WT: the toe link's orientation (3 x 3).
        contact_W: front and rear toe contact points as columns (3 x 2, m).
        J_contact: their translational Jacobians, front rows then rear rows (6 x nv).
        J_rod: Jacobian of the achilles rod length (1 x nv flattened to nv): the rate at which
            the rod's two anchors separate, per unit ``v``.
        vertical_force_terms_N: the foot-load estimate's force at zero toe torque (N) and
            its change per N m of toe torque (:class:`control.estimation.FootLoadEstimator`).
        clearance_m: height of the leg's lowest foot contact point above the other leg's
            (m).
    """


class StanceOutputs:
    """The outputs ``(h, J_v, hdot, hdot_rigid, J_motor)`` by stance, views made when first
    read and kept."""

    __slots__ = ("_made", "_parts", "_values")

    def __init__(self, values: np.ndarray, parts: dict[str, list]):
        self._values, self._parts, self._made = values, parts, {}

    def __getitem__(self, stance: str) -> tuple[np.ndarray, ...]:
        made = self._made.get(stance)
        if made is None:
            values = self._values
            made = self._made[stance] = tuple(
                values[part].reshape(shape) for part, shape in self._parts[stance]
            )
        return made


@dataclass
class KinematicsSnapshot:
    """The kinematic quantities at one state ``(q, v)`` (world frame).

    Attributes:
        q: generalized positions.
        v: generalized velocities.
        R_WP: pelvis orientation (3 x 3).
        legs: :class:`LegState` by side.
        gravity: gravity generalized forces ``tau_g(q)`` (nv, N or N m).
        com_W: whole-robot centre of mass (m).
        com_velocity_W: its velocity (m/s).
        outputs: per stance, the virtual outputs ``(h, J_v, hdot, hdot_rigid)`` of
            :class:`control.output_kinematics.OutputState`.
    """

    q: np.ndarray
    v: np.ndarray
    R_WP: np.ndarray
    legs: dict[str, LegState]
    gravity: np.ndarray
    com_W: np.ndarray
    com_velocity_W: np.ndarray
    outputs: StanceOutputs

    @property
    def J_rod(self) -> np.ndarray:
        """The two rods' length Jacobians, left then right (2 x nv; a copy)."""
        return np.vstack([self.legs[side].J_rod for side in SIDES])


class StateKinematics:
    """Reads a :class:`KinematicsSnapshot` from a float Cassie plant (either variant).

    All quantities come from one evaluation of the plant's compiled kinematics
    (:class:`control.kinematics_function.KinematicsFunction`).

    Args:
        plant: a finalized float Cassie plant (it may hold a ground too).
        compiled: compile the kinematics with ``gcc`` (else CasADi's virtual machine).
    """

    def __init__(self, plant: MultibodyPlant, *, compiled: bool = True) -> None:
        self.plant = plant
        self.function = KinematicsFunction(plant, compiled=compiled)
        slices = self.function.slices
        self._legs = {
            side: {name: slices[f"{side}.{name}"] for name in LEG_FIELDS} for side in SIDES
        }
        self._outputs = {
            stance: [slices[f"outputs_{stance}.{name}"] for name in OUTPUT_FIELDS]
            for stance in SIDES
        }
        self._body = [slices[name] for name in ("R_WP", "gravity", "com_W", "com_velocity_W")]
        self._current: KinematicsSnapshot | None = None

    def read(self, q: np.ndarray, v: np.ndarray) -> KinematicsSnapshot:
        """The snapshot at ``(q, v)`` (its arrays are views of one array of its own)."""
        return self._snapshot(self.function(q, v), q, v)

    def update(self, q: np.ndarray, v: np.ndarray) -> KinematicsSnapshot:
        """The snapshot at ``(q, v)`` in this reader's own snapshot: the same object, arrays
        and views at every call, overwritten by the next (for a caller that uses one state
        at a time, such as a control tick)."""
        values = self.function.evaluate(q, v)
        snapshot = self._current
        if snapshot is None:
            snapshot = self._current = self._snapshot(values, q, v)
        else:
            snapshot.q, snapshot.v = q, v
        return snapshot

    def _snapshot(self, values: np.ndarray, q: np.ndarray, v: np.ndarray) -> KinematicsSnapshot:
        """The snapshot whose arrays are views of ``values``."""
        R_WP, gravity, com_W, com_velocity_W = (
            values[part].reshape(shape) for part, shape in self._body
        )
        return KinematicsSnapshot(
            q=q,
            v=v,
            R_WP=R_WP,
            legs={side: LegState(values, parts) for side, parts in self._legs.items()},
            gravity=gravity,
            com_W=com_W,
            com_velocity_W=com_velocity_W,
            outputs=StanceOutputs(values, self._outputs),
        )
