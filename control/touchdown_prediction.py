"""The centre-of-mass velocity at the nominal touchdown as the 3D-LIP predicts it, and the
same prediction along the library's own gaits.

The prediction propagates the centre of mass, relative to the stance foot, as a linear
inverted pendulum (:func:`planning.lip.pendulum.lip_state`) from now to the end of the
nominal step. Along a walking gait it is nearly constant over the step (within about
0.05 m/s laterally on the shipped gaits, against a 0.3 m/s swing of the velocity itself),
so it says early and without the phase lag of a velocity average where the step will end.
The lateral speed regulation (:mod:`control.regulation`) compares the robot's prediction
with the gait's own at the same phase, which cancels what the pendulum model leaves out.
The same table holds the gaits' pelvis yaw by speed and phase, against which the heading
regulation measures the heading walked.

Frames: the heading frame is the world frame turned by the pelvis yaw (x ahead, y left);
the stance foot is the midpoint of its two toe contact points.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence

import numpy as np

from cassie_model.builder import make_plant
from cassie_model.coordinates import pelvis_yaw_rad, to_heading
from cassie_model.kinematics import CassieKinematics
from gaitlib.core.library import speed_bracket
from optimize.gait import Gait
from planning.lip.pendulum import lip_velocity_mps


def com_state_H(
    com_W: np.ndarray, com_velocity_W: np.ndarray, stance_contact_W: np.ndarray, yaw_rad: float
) -> tuple[np.ndarray, np.ndarray]:
    """Centre of mass relative to the stance foot (m) and its velocity (m/s), horizontal
    components in the heading frame of ``yaw_rad``.

    Args:
        com_W: centre of mass in the world (m).
        com_velocity_W: its velocity (m/s).
        stance_contact_W: the stance foot's contact points as columns (3 x n, m); the foot is
            their mean.
        yaw_rad: pelvis heading (rad).
    """
    position, velocity = com_state_values_H(com_W, com_velocity_W, stance_contact_W, yaw_rad)
    return np.array(position), np.array(velocity)


def com_state_values_H(
    com_W: np.ndarray, com_velocity_W: np.ndarray, stance_contact_W: np.ndarray, yaw_rad: float
) -> tuple[tuple[float, float], tuple[float, float]]:
    """:func:`com_state_H` as floats (for code run at every control tick)."""
    feet_x, feet_y = stance_contact_W[:2].tolist()
    com_x, com_y, _ = com_W.tolist()
    x, y = com_x - sum(feet_x) / len(feet_x), com_y - sum(feet_y) / len(feet_y)
    vx, vy, _ = com_velocity_W.tolist()
    return to_heading(yaw_rad, x, y), to_heading(yaw_rad, vx, vy)


def predicted_touchdown_velocity_H(
    com_from_foot_H: np.ndarray, com_velocity_H: np.ndarray, remaining_s: float, tc_s: float
) -> np.ndarray:
    """Centre-of-mass velocity (m/s, heading frame) at the end of the step, by the LIP.

    Args:
        com_from_foot_H: centre of mass relative to the stance foot (m).
        com_velocity_H: its velocity (m/s).
        remaining_s: time to the nominal touchdown (s, clipped at 0).
        tc_s: pendulum time constant ``sqrt(z / g)`` (s).

    >>> v = predicted_touchdown_velocity_H(np.array([0.0, 0.1]), np.zeros(2), 0.0, 0.3)
    >>> v.tolist()
    [0.0, 0.0]
    """
    return np.array(predicted_touchdown_velocity_values_H(
        np.asarray(com_from_foot_H, dtype=float).tolist(),
        np.asarray(com_velocity_H, dtype=float).tolist(), remaining_s, tc_s,
    ))  # fmt: skip


def predicted_touchdown_velocity_values_H(
    com_from_foot_H: Sequence[float], com_velocity_H: Sequence[float], remaining_s: float,
    tc_s: float,
) -> list[float]:  # fmt: skip
    """:func:`predicted_touchdown_velocity_H` on floats (for code run at every control tick)."""
    return lip_velocity_mps(com_from_foot_H, com_velocity_H, max(remaining_s, 0.0), tc_s)


class NominalTouchdownPrediction:
    """The gaits' own predicted touchdown velocity, and their pelvis yaw, by speed and phase
    (right stance).

    Args:
        speeds_mps: gait speeds (S,), increasing.
        phases: phases of the samples (N,), from 0 to 1.
        velocity_H: predictions ``(S, N, 2)`` (m/s, heading frame) of right-stance gaits.
        yaw_rad: the gaits' pelvis yaw ``(S, N)`` (rad) at the same samples (zero if omitted).
    """

    def __init__(
        self,
        speeds_mps: np.ndarray,
        phases: np.ndarray,
        velocity_H: np.ndarray,
        yaw_rad: np.ndarray | None = None,
    ):
        self.speeds_mps = np.asarray(speeds_mps, dtype=float)
        self.phases = np.asarray(phases, dtype=float)
        self.velocity_H = np.asarray(velocity_H, dtype=float)
        self.yaw_rad = (
            np.zeros(self.velocity_H.shape[:2])
            if yaw_rad is None
            else np.asarray(yaw_rad, dtype=float)
        )
        self._rows: dict[float, np.ndarray] = {}
        self._phase_list = self.phases.tolist()

    @classmethod
    def from_gaits(cls, gaits: Sequence[Gait], *, tc_s: float) -> NominalTouchdownPrediction:
        """Predictions at the knots of right-stance gaits of the fixed-spring model.

        Raises:
            ValueError: no gaits, a left-stance gait, or gaits with different knot phases.
        """
        if not gaits:
            raise ValueError("no gaits to predict touchdown velocities from")
        if any(gait.problem.stance != "right" for gait in gaits):
            raise ValueError("the touchdown predictions need right-stance gaits")
        plant = make_plant(variant="fixed")
        context, kin = plant.CreateDefaultContext(), CassieKinematics(plant)
        gaits = sorted(gaits, key=lambda gait: gait.speed_mps)
        phases = gaits[0].times_s / gaits[0].times_s[-1]
        rows, yaws = [], []
        for gait in gaits:
            step_time_s = gait.times_s[-1]
            if not np.allclose(gait.times_s / step_time_s, phases):
                raise ValueError("the gaits' knot phases differ")
            row = []
            for t, q, v in zip(gait.times_s, gait.q, gait.v, strict=True):
                plant.SetPositionsAndVelocities(context, np.concatenate([q, v]))
                com_H, com_velocity_H = com_state_H(
                    plant.CalcCenterOfMassPositionInWorld(context),
                    plant.CalcCenterOfMassTranslationalVelocityInWorld(context),
                    kin.contact_points_W(context, "right"),
                    pelvis_yaw_rad(q),
                )
                row.append(
                    predicted_touchdown_velocity_H(com_H, com_velocity_H, step_time_s - t, tc_s)
                )
            rows.append(row)
            yaws.append([pelvis_yaw_rad(q) for q in gait.q])
        return cls(np.array([gait.speed_mps for gait in gaits]), phases, np.array(rows),
                   np.array(yaws))  # fmt: skip

    def at(self, speed_mps: float, tau: float, stance: str) -> np.ndarray:
        """The prediction (m/s, heading frame) at a speed and phase, for ``stance``.

        Linear in phase and in speed, held at the ends; a left stance mirrors y.
        """
        return np.array(self.state_at(speed_mps, tau, stance)[:2])

    def pelvis_yaw_at(self, speed_mps: float, tau: float, stance: str) -> float:
        """The gaits' pelvis yaw (rad) at a speed and phase, for ``stance``: the yaw the
        gait turns the pelvis by about its walking direction (world x). Linear in phase and
        speed, held at the ends; a left stance mirrors it."""
        return self.state_at(speed_mps, tau, stance)[2]

    def state_at(self, speed_mps: float, tau: float, stance: str) -> tuple[float, float, float]:
        """:meth:`at` and :meth:`pelvis_yaw_at` at once: ``(vx m/s, vy m/s, yaw rad)``."""
        vx, vy, yaw = self._row(speed_mps, tau)
        return (vx, -vy, -yaw) if stance == "left" else (vx, vy, yaw)

    def _row(self, speed_mps: float, tau: float) -> tuple[float, float, float]:
        """(vx, vy, pelvis yaw) of the right-stance gaits at a speed and phase."""
        tau = min(max(float(tau), 0.0), 1.0)
        rows = self._rows.get(speed_mps)
        if rows is None:
            (i, j, w), _ = speed_bracket(self.speeds_mps, speed_mps)
            table = np.concatenate([self.velocity_H, self.yaw_rad[..., None]], axis=2)
            rows = ((1.0 - w) * table[i] + w * table[j]).tolist()
            if len(self._rows) >= 8:
                self._rows.clear()
            self._rows[speed_mps] = rows
        phases = self._phase_list
        k = max(min(bisect.bisect_right(phases, tau), len(phases) - 1), 1)
        w = (tau - phases[k - 1]) / (phases[k] - phases[k - 1])
        (vx0, vy0, yaw0), (vx1, vy1, yaw1) = rows[k - 1], rows[k]
        return (1.0 - w) * vx0 + w * vx1, (1.0 - w) * vy0 + w * vy1, (1.0 - w) * yaw0 + w * yaw1


class LateralTouchdownPrediction:
    """:class:`NominalTouchdownPrediction` over lateral speed too: one per stored lateral
    speed, linear between them, held at the ends. A left step's is the right step's at the
    opposite lateral speed, y mirrored (the two steps of a lateral gait are each other's
    mirror images at opposite lateral speeds).

    Args:
        by_lateral_mps: lateral speed (m/s) -> the prediction of the right-stance gaits
            there.
    """

    def __init__(self, by_lateral_mps: dict[float, NominalTouchdownPrediction]) -> None:
        if not by_lateral_mps:
            raise ValueError("no gaits to predict touchdown velocities from")
        self.lateral_mps = np.array(sorted(by_lateral_mps), dtype=float)
        self._predictions = [by_lateral_mps[v] for v in self.lateral_mps]
        # the lateral bracket of the last few lateral speeds, keyed by value and sign (a
        # lookup's lateral speed changes only at a stance switch)
        self._brackets: dict[tuple[float, float], tuple[int, int, float]] = {}
        # every table entry finite: at a weight of 0 the lower prediction is then the result
        self._finite = all(
            np.isfinite(p.velocity_H).all() and np.isfinite(p.yaw_rad).all()
            for p in self._predictions
        )

    def at(self, speed_mps: float, tau: float, stance: str, lateral_mps: float = 0.0):
        """The prediction (m/s, heading frame) at a speed, phase and lateral speed."""
        return np.array(self.state_at(speed_mps, tau, stance, lateral_mps)[:2])

    def pelvis_yaw_at(self, speed_mps: float, tau: float, stance: str,
                      lateral_mps: float = 0.0) -> float:  # fmt: skip
        """The gaits' pelvis yaw (rad) at a speed, phase and lateral speed
        (:meth:`NominalTouchdownPrediction.pelvis_yaw_at`)."""
        return self.state_at(speed_mps, tau, stance, lateral_mps)[2]

    def state_at(self, speed_mps: float, tau: float, stance: str,
                 lateral_mps: float = 0.0) -> tuple[float, ...]:  # fmt: skip
        """:meth:`at` and :meth:`pelvis_yaw_at` at once: ``(vx m/s, vy m/s, yaw rad)``."""
        if len(self._predictions) == 1:  # straight gaits only
            return self._predictions[0].state_at(speed_mps, tau, stance)
        own = -lateral_mps if stance == "left" else lateral_mps
        key = (own, math.copysign(1.0, own))
        bracket = self._brackets.get(key)
        if bracket is None:
            bracket, _ = speed_bracket(self.lateral_mps, own)
            if len(self._brackets) >= 8:
                self._brackets.clear()
            self._brackets[key] = bracket
        i, j, w = bracket
        low = self._predictions[i].state_at(speed_mps, tau, stance)
        if j == i:
            return low
        # on a stored lateral speed: (1 - 0) a + 0 b is a itself for a finite b and a != 0
        if w == 0.0 and self._finite and 0.0 not in low:
            return low
        (a0, a1, a2), (b0, b1, b2) = low, self._predictions[j].state_at(speed_mps, tau, stance)
        return (1.0 - w) * a0 + w * b0, (1.0 - w) * a1 + w * b1, (1.0 - w) * a2 + w * b2
