"""Closed-form solutions of the linear inverted pendulum (LIP), 2D and 3D (paper section 3).

Conventions: horizontal coordinates are measured from the pendulum pivot (the stance foot)
unless a function says otherwise; metres, seconds, m/s. The 3D-LIP moves its point mass on a
constraint plane ``z = kx x + ky y + zc``; the leg force ``f = M g r / zc`` keeps it there and
the horizontal motion obeys ``x'' = (g / zc) x`` and ``y'' = (g / zc) y`` independently of the
plane slope, so the 3D solution is the 2D one applied to each horizontal axis.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

STANDARD_GRAVITY_MPS2 = 9.81


def time_constant_s(com_height_m: float, gravity_mps2: float = STANDARD_GRAVITY_MPS2) -> float:
    """Return the LIP time constant ``Tc = sqrt(zc / g)``.

    Args:
        com_height_m: Height ``zc`` of the constraint plane above the pivot, metres (> 0).
        gravity_mps2: Gravitational acceleration, m/s^2 (> 0).

    Returns:
        ``Tc`` in seconds.

    >>> round(time_constant_s(0.85, 9.81), 6)
    0.294357
    """
    return math.sqrt(com_height_m / gravity_mps2)


def lip_state(
    position_m: ArrayLike, velocity_mps: ArrayLike, time_s: ArrayLike, tc_s: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Propagate the LIP ``x'' = x / Tc^2`` in closed form.

    ``x(t) = x0 cosh(t/Tc) + Tc v0 sinh(t/Tc)``, ``v(t) = x0/Tc sinh(t/Tc) + v0 cosh(t/Tc)``.
    Inputs broadcast, so a 2-vector position gives the 3D-LIP horizontal motion.

    Args:
        position_m: Initial position relative to the pivot, metres.
        velocity_mps: Initial velocity, m/s.
        time_s: Elapsed time since the initial state, seconds.
        tc_s: Time constant ``Tc``, seconds.

    Returns:
        ``(position_m, velocity_mps)`` at ``time_s``.

    >>> x, v = lip_state(0.1, 0.0, 0.0, 0.3)
    >>> float(x), float(v)
    (0.1, 0.0)
    """
    x0 = np.asarray(position_m, dtype=float)
    v0 = np.asarray(velocity_mps, dtype=float)
    tau = np.asarray(time_s, dtype=float) / tc_s
    cosh, sinh = np.cosh(tau), np.sinh(tau)
    return x0 * cosh + tc_s * v0 * sinh, x0 / tc_s * sinh + v0 * cosh


def lip_velocity_mps(
    position_m: Sequence[float], velocity_mps: Sequence[float], time_s: float, tc_s: float
) -> list[float]:
    """The velocity of :func:`lip_state` on plain floats, per axis (for code run at every
    control tick, where NumPy's per-call cost exceeds the arithmetic).

    >>> lip_velocity_mps([0.1, 0.0], [0.0, 0.2], 0.0, 0.3)
    [0.0, 0.2]
    """
    tau = time_s / tc_s
    cosh, sinh = math.cosh(tau), math.sinh(tau)
    return [x0 / tc_s * sinh + v0 * cosh for x0, v0 in zip(position_m, velocity_mps, strict=True)]


def orbital_energy(position_m: ArrayLike, velocity_mps: ArrayLike, tc_s: float) -> NDArray:
    """Return the LIP orbital energy ``E = v^2 / 2 - (g / zc) x^2 / 2`` per axis, m^2/s^2.

    It is conserved along any LIP trajectory (``g / zc = 1 / Tc^2``).

    >>> float(orbital_energy(0.0, 1.0, 0.3))
    0.5
    """
    x = np.asarray(position_m, dtype=float)
    v = np.asarray(velocity_mps, dtype=float)
    return 0.5 * v**2 - 0.5 * x**2 / tc_s**2


@dataclass(frozen=True)
class StepHyperbolics:
    """The constants of one support phase: ``Tc``, ``C = cosh(Tsup/Tc)``, ``S = sinh(Tsup/Tc)``.

    Attributes:
        support_time_s: Support time ``Tsup``, seconds.
        tc_s: Time constant ``Tc``, seconds.
        cosh: ``C``, dimensionless.
        sinh: ``S``, dimensionless.
    """

    support_time_s: float
    tc_s: float
    cosh: float
    sinh: float

    @classmethod
    def from_support_time(cls, *, tc_s: float, support_time_s: float) -> StepHyperbolics:
        """Build the constants for a support time ``Tsup`` (seconds) and ``Tc`` (seconds)."""
        ratio = support_time_s / tc_s
        return cls(support_time_s, tc_s, math.cosh(ratio), math.sinh(ratio))


def walk_primitive_velocity(
    end_position_m: ArrayLike, constants: StepHyperbolics
) -> NDArray[np.float64]:
    """Return the terminal velocity of the walk primitive ending at ``(xbar, ybar)``.

    The walk primitive starts at ``(-xbar, ybar)`` with velocity ``(vx, -vy)`` and ends, after
    ``Tsup``, at ``(xbar, ybar)`` with ``(vx, vy)``, both relative to the pivot, in the frame of
    the step (x forward). Its symmetry gives ``vx = xbar (C + 1) / (Tc S)`` and
    ``vy = ybar (C - 1) / (Tc S)``.

    Args:
        end_position_m: ``(xbar, ybar)`` in metres, step frame.
        constants: Support-phase constants.

    Returns:
        ``(vx, vy)`` in m/s, step frame.
    """
    xbar, ybar = np.asarray(end_position_m, dtype=float)
    scale = constants.tc_s * constants.sinh
    return np.array([xbar * (constants.cosh + 1.0) / scale, ybar * (constants.cosh - 1.0) / scale])


@dataclass(frozen=True)
class ConstraintPlane:
    """Constraint plane of the 3D-LIP, written about the pivot (stance foot).

    ``z = height_m + slope_x (x - pivot_x) + slope_y (y - pivot_y)`` in the world frame, where
    ``height_m`` is the plane's world height above the pivot point ``(pivot_x, pivot_y)``.

    Attributes:
        pivot_xy_m: Pivot position (x, y), metres, world frame.
        height_m: World height of the plane over the pivot, metres.
        slope_x: ``kx``, dimensionless.
        slope_y: ``ky``, dimensionless.
    """

    pivot_xy_m: tuple[float, float]
    height_m: float
    slope_x: float
    slope_y: float

    def height_at(self, xy_m: ArrayLike) -> NDArray[np.float64]:
        """Return the plane height (metres) at world points ``xy_m`` of shape (..., 2)."""
        xy = np.asarray(xy_m, dtype=float)
        dx = xy[..., 0] - self.pivot_xy_m[0]
        dy = xy[..., 1] - self.pivot_xy_m[1]
        return self.height_m + self.slope_x * dx + self.slope_y * dy

    def rate_along(self, velocity_xy_mps: ArrayLike) -> NDArray[np.float64]:
        """Return ``dz/dt`` (m/s) of a point moving on the plane with horizontal velocity."""
        v = np.asarray(velocity_xy_mps, dtype=float)
        return self.slope_x * v[..., 0] + self.slope_y * v[..., 1]

    def world_intercept_m(self) -> float:
        """Return ``zc`` of the paper's form ``z = kx x + ky y + zc`` (world), metres."""
        px, py = self.pivot_xy_m
        return self.height_m - self.slope_x * px - self.slope_y * py
