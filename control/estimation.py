"""What the walking controller estimates from the state: walking velocity and foot loads.

* :class:`VelocityEstimator`: the pelvis velocity averaged over a sliding time window (m/s,
  the average displacement of the pelvis origin over the window, so a periodic gait reads
  its own average speed at every phase when the window is one step), rotated into the
  heading frame of the current pelvis yaw.
* :class:`FootLoadEstimator`: the vertical ground force on a foot (N) from that leg's two
  leaf-spring deflections, the way Cassie senses contact without force sensors. The ground's
  wrench on the foot, taken at the toe joint as a force ``f`` in the world x-z plane and a
  moment about the toe axis, and the achilles rod force ``lambda`` are the four unknowns of
  the static balance of the leg's three passive joints (shin spring, tarsus, heel spring:
  spring torques ``K delta``, none on the tarsus) and of its toe joint (the commanded toe
  motor torque), gravity included. Leg inertia, joint damping and the lateral force are
  ignored: standing, the estimate is within 1 % of the simulated contact force; in a
  swinging leg it reads up to about +-40 N with no contact (over 100 N just after liftoff,
  35 to 50 N for tens of ms as a fast swing brakes). :meth:`FootLoadEstimator.clearance_m`,
  the foot's height above the other foot from the leg kinematics, tells those apart.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from cassie_model.coordinates import to_heading
from control.state_kinematics import KinematicsSnapshot

_SAMPLES: dict[tuple[float, float], int] = {}
"""Samples per (window, sample period) made so far (:meth:`VelocityEstimator.on`)."""


class VelocityEstimator:
    """Sliding-window average of the pelvis horizontal velocity.

    Call :meth:`add` at a steady rate; until the window has filled, the average runs over the
    samples so far (the first sample alone gives zero). The samples live in one vector,
    ``[count, times (size), x y pairs (2 size)]``, of the estimator's own or given as
    ``storage`` (e.g. a view of a Drake discrete state, which the estimator then updates in
    place).

    Args:
        window_s: window length (s).
        sample_period_s: time between :meth:`add` calls (s).
        storage: a vector of :meth:`storage_size` entries holding an estimator's samples
            (all zeros: none yet), or ``None`` for a new one.
    """

    def __init__(
        self, window_s: float, sample_period_s: float, storage: np.ndarray | None = None
    ) -> None:
        if storage is None:
            storage = np.zeros(self.storage_size(window_s, sample_period_s))
        self._attach(self.window_samples(window_s, sample_period_s), storage)

    def _attach(self, size: int, storage: np.ndarray) -> None:
        """Keep ``size`` samples in ``storage`` (views of its times and x y pairs)."""
        self._size, self._data = size, storage
        self._t = storage[1 : 1 + size]
        self._xy = storage[1 + size :].reshape(size, 2)

    @classmethod
    def on(cls, window_s: float, sample_period_s: float, storage: np.ndarray) -> VelocityEstimator:
        """The estimator on ``storage`` (as ``VelocityEstimator(window_s, sample_period_s,
        storage)``), its sample count kept per window and period: made at every control
        tick on the tick's memory."""
        key = (window_s, sample_period_s)
        size = _SAMPLES.get(key)
        if size is None:
            size = _SAMPLES[key] = cls.window_samples(window_s, sample_period_s)
        estimator = cls.__new__(cls)
        estimator._attach(size, storage)
        return estimator

    @staticmethod
    def window_samples(window_s: float, sample_period_s: float) -> int:
        """Samples kept: the window's periods plus one."""
        return max(int(round(window_s / sample_period_s)), 1) + 1

    @classmethod
    def storage_size(cls, window_s: float, sample_period_s: float) -> int:
        """Length of the vector that holds an estimator's samples."""
        return 1 + 3 * cls.window_samples(window_s, sample_period_s)

    def add(self, time_s: float, pelvis_xy_W: Sequence[float]) -> None:
        """Record the pelvis position (m, world x and y) at ``time_s``."""
        count = int(self._data[0])
        k = count % self._size
        self._xy[k], self._t[k] = pelvis_xy_W, time_s
        self._data[0] = count + 1

    def velocity_W(self) -> np.ndarray:
        """Average velocity (m/s, world x and y) over the window."""
        return np.array(self._velocity_W())

    def velocity_H(self, yaw_rad: float) -> tuple[float, float]:
        """Average velocity (m/s) in the heading frame of ``yaw_rad`` (x forward, y left)."""
        return to_heading(yaw_rad, *self._velocity_W())

    def _velocity_W(self) -> tuple[float, float]:
        count = int(self._data[0])
        if count < 2:
            return 0.0, 0.0
        newest = (count - 1) % self._size
        oldest = 0 if count <= self._size else count % self._size
        t, xy = self._t, self._xy
        span = float(t[newest] - t[oldest])
        (x1, y1), (x0, y0) = xy[newest].tolist(), xy[oldest].tolist()
        return (x1 - x0) / span, (y1 - y0) / span


class FootLoadEstimator:
    """Vertical ground force on a foot from its leaf-spring deflections (module docstring).

    The balance is solved symbolically in the tick's compiled kinematics
    (:mod:`control.kinematics_function`), which gives the force at zero toe torque and its
    change per N m of toe torque; this class combines them with the commanded toe torque.
    """

    @staticmethod
    def clearance_m(snapshot: KinematicsSnapshot, side: str) -> float:
        """Height (m) of ``side``'s lowest foot contact point above the other foot's, from the
        leg kinematics (spring deflections included); about 0 with both feet down on flat
        ground.
        """
        return float(snapshot.legs[side].clearance_m)

    @staticmethod
    def vertical_force_N(snapshot: KinematicsSnapshot, side: str, toe_torque_Nm: float) -> float:
        """Estimated upward ground force on ``side``'s foot (N); about 0 in the air.

        Args:
            snapshot: the kinematics at the state.
            side: ``"left"`` or ``"right"``.
            toe_torque_Nm: the toe motor torque of that leg (N m).
        """
        at_zero, per_torque = snapshot.legs[side].vertical_force_terms_N.tolist()
        return at_zero + per_torque * toe_torque_Nm
