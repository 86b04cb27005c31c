"""Artificial potential field (APF) planner with local-minimum detection and escape.

Frame and units: world frame, positions in metres. The potential U is a *velocity potential*:
its negative gradient is a velocity in m/s, so the attractive gain is in 1/s and the
repulsive gain in m^4/s. Gradient descent integrates ``q <- q - time_step_s * grad U`` with the
speed ``|grad U|`` clipped to ``speed_limit_mps``; ``time_step_s`` is the descent step size.

Potentials (Choset et al., *Principles of Robot Motion*, ch. 4):

* attractive, with d = |q - q_goal|: quadratic ``0.5 * zeta * d**2`` for d <= d*, conic
  ``d* * zeta * d - 0.5 * zeta * d***2`` beyond (value and gradient continuous at d*);
* repulsive, per obstacle, with D(q) = |q - c| - r - robot radius the gap between the robot disc
  and the obstacle: ``0.5 * eta * (1/D - 1/Q*)**2`` for D <= Q*, else 0; its gradient is
  ``eta * (1/Q* - 1/D) / D**2 * grad D`` with ``grad D = (q - c) / |q - c|``.

Local minima are detected when the descent is away from the goal and either the gradient is
small (a true minimum or a saddle) or the robot has stalled: it moved less than
``stall_radius_m`` over the last ``stall_window_steps`` steps (which also catches oscillation).

Escape strategy, **boundary following** (a DistBug-style rule applied to the potential field):
at a local minimum q_m the robot stops descending and follows the boundary of the obstacle
nearest to it at a chosen gap c. Each step moves at the speed limit along the tangent of the
nearest obstacle, ``s * rot90(grad D)``, plus a proportional correction along ``grad D`` that
pulls the gap back to c. Because the "nearest obstacle" switches exactly where the offset
circles of two obstacles meet, the robot traces the boundary of the *union* of the circles, so
overlapping circles (a wall, a U-shaped pocket) are followed as one shape; passages narrower
than 2c count as closed. The robot leaves the boundary and resumes gradient descent once it is
``leave_margin_m`` closer to the goal than where the following began *and* the goal lies on
the free side of the followed obstacle, ``(q_goal - q) . grad D > 0``, so the attractive pull
no longer drives it back into the trap. Unlike a random walk this is deterministic and, for a
connected boundary with the goal outside it, reaches a leave point within one lap;
``max_follow_length_m`` bounds a lap when the goal is enclosed.

Which escape, **chosen by rollouts** (``rollout_choice``): being a planner, not a reactive
controller, it tries every candidate escape and simulates each to the goal. A candidate is a
start point, a gap of ``follow_clearances_m`` and a side (s = +1 or -1). The start is q_m or a
backtrack point: where the trapped descent first came within each of ``backtrack_gaps_m`` of
the obstacle union holding q_m, so the planned path need not enter the trap and come out again
(the backtracking of Barraquand and Latombe's randomized potential-field planner, with boundary
following in place of its random walk). Each detour is rolled out by descent to the goal,
escaping further minima by the simple rule below; a rollout that falls back into the same trap
(a minimum within ``revisit_radius_m`` of q_m) is rejected. The candidate with the shortest
path from the start of the trapped descent through the detour and the rollout to the goal is
taken, and the trapped descent beyond its start point is dropped from the path. The simple rule
(used inside the rollouts, as the fallback when no rollout reaches the goal, and alone with
``rollout_choice=False``): follow from q_m, at the first gap where a side reaches a leave
point, the side with the shorter detour; when trapped again near an earlier local minimum, the
other side. The rollouts make an escape cost tens of descents (a bound on the length ends a
rollout once it cannot beat the best candidate so far).
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, fields

import numpy as np

from planning.errors import PlanningInputError, require_numbers
from planning.paths.path_geometry import path_length_m
from planning.paths.scene import Scene


@dataclass(frozen=True)
class ApfConfig:
    """Potential field and gradient-descent parameters.

    Attributes:
        attractive_gain_per_s: zeta; the attractive speed is ``zeta * d`` inside d* (1/s).
        attractive_switch_distance_m: d*, where the attraction turns from quadratic to conic (m).
        repulsive_gain_m4_per_s: eta of the repulsive potential (m^4/s).
        repulsive_influence_m: Q*, the gap beyond which an obstacle does not repel (m).
        time_step_s: Gradient-descent step size: the step is ``time_step_s * velocity`` (s).
        speed_limit_mps: Maximum speed of a step (m/s).
        goal_tolerance_m: The goal counts as reached within this distance (m).
        max_iterations: Upper bound on the number of path steps (descent and escape).
        gradient_tolerance_mps: A gradient smaller than this away from the goal is a local
            minimum (m/s).
        stall_window_steps: Number of steps over which stalling is measured.
        stall_radius_m: Moving less than this over the stall window is a local minimum (m).
    """

    attractive_gain_per_s: float = 1.0
    attractive_switch_distance_m: float = 1.0
    repulsive_gain_m4_per_s: float = 0.05
    repulsive_influence_m: float = 1.0
    time_step_s: float = 0.05
    speed_limit_mps: float = 1.0
    goal_tolerance_m: float = 0.1
    max_iterations: int = 4000
    gradient_tolerance_mps: float = 1e-3
    stall_window_steps: int = 40
    stall_radius_m: float = 0.1

    def __post_init__(self) -> None:
        require_numbers(self, [f.name for f in fields(self)], positive=True)


@dataclass(frozen=True)
class EscapeConfig:
    """Boundary-following escape from local minima (see the module docstring).

    Attributes:
        follow_clearances_m: Gaps to keep between the robot disc and the followed obstacle:
            all are candidates of the rollout choice, the simple rule tries them in order until
            one gives a detour; a smaller gap lets the robot follow one obstacle through a
            passage that the larger gap would treat as closed (m).
        clearance_gain_per_m: Weight of the gap correction relative to the unit tangent (1/m).
        leave_margin_m: Leave the boundary once this much closer to the goal than the local
            minimum (m).
        max_follow_length_m: Give up after following one boundary for this distance (m).
        max_escapes: Give up after this many local minima.
        revisit_radius_m: A local minimum within this distance of an earlier one counts as the
            same trap, and the other following side is taken (m).
        rollout_choice: Choose each escape by rollouts (start, gap and side whose continuation
            to the goal is shortest); False takes the shortest detour from the minimum at the
            first gap that gives one (the rule used inside the rollouts).
        backtrack_gaps_m: Besides the minimum, start the escape (rollout choice only) where
            the descent first came within each of these gaps of the obstacle union that holds
            the minimum; empty: escapes start at the minimum (m).
    """

    follow_clearances_m: tuple[float, ...] = (0.3, 0.15)
    clearance_gain_per_m: float = 4.0
    leave_margin_m: float = 0.2
    max_follow_length_m: float = 60.0
    max_escapes: int = 10
    revisit_radius_m: float = 0.5
    rollout_choice: bool = True
    backtrack_gaps_m: tuple[float, ...] = (1.0, 0.5)

    def __post_init__(self) -> None:
        for name in ("follow_clearances_m", "backtrack_gaps_m"):
            gaps = getattr(self, name)
            if (not gaps and name == "follow_clearances_m") or not all(
                isinstance(g, (int, float)) and math.isfinite(g) and g > 0 for g in gaps
            ):
                raise PlanningInputError(
                    f"EscapeConfig.{name} must be positive numbers, got {gaps}"
                )
        if not isinstance(self.rollout_choice, bool):
            raise PlanningInputError(
                f"EscapeConfig.rollout_choice must be a bool, got {self.rollout_choice!r}"
            )
        tuples = ("follow_clearances_m", "backtrack_gaps_m", "rollout_choice")
        require_numbers(self, [f.name for f in fields(self) if f.name not in tuples], positive=True)


class ApfStatus(enum.Enum):
    """How an APF run ended."""

    REACHED = "reached"
    LOCAL_MINIMUM = "local_minimum"
    ESCAPE_FAILED = "escape_failed"
    COLLISION = "collision"
    OUT_OF_BOUNDS = "out_of_bounds"
    MAX_ITERATIONS = "max_iterations"


@dataclass(frozen=True)
class ApfResult:
    """Outcome of :func:`plan_apf`.

    Attributes:
        path_m: Visited positions, shape (N, 2), world frame, metres; starts at the start.
        times_s: Time of each position, shape (N,), seconds from the start.
        status: Why the run ended.
        local_minima_m: Positions where a local minimum was detected, shape (K, 2), metres.
    """

    path_m: np.ndarray
    times_s: np.ndarray
    status: ApfStatus
    local_minima_m: np.ndarray

    @property
    def success(self) -> bool:
        """True if the goal was reached."""
        return self.status is ApfStatus.REACHED


def attractive_potential(q_m: np.ndarray, goal_m: np.ndarray, config: ApfConfig) -> float:
    """Attractive potential at ``q_m``: quadratic within d*, conic beyond (m^2/s).

    >>> config = ApfConfig(attractive_gain_per_s=2.0, attractive_switch_distance_m=1.0)
    >>> attractive_potential(np.array([0.5, 0.0]), np.zeros(2), config)
    0.25
    >>> attractive_potential(np.array([3.0, 0.0]), np.zeros(2), config)
    5.0
    """
    zeta, d_star = config.attractive_gain_per_s, config.attractive_switch_distance_m
    distance = float(np.linalg.norm(np.asarray(q_m, dtype=float) - goal_m))
    if distance <= d_star:
        return 0.5 * zeta * distance**2
    return d_star * zeta * distance - 0.5 * zeta * d_star**2


def attractive_gradient(q_m: np.ndarray, goal_m: np.ndarray, config: ApfConfig) -> np.ndarray:
    """Gradient of :func:`attractive_potential` (m/s); magnitude capped at zeta * d*."""
    zeta, d_star = config.attractive_gain_per_s, config.attractive_switch_distance_m
    offset = np.asarray(q_m, dtype=float) - goal_m
    distance = float(np.linalg.norm(offset))
    if distance <= d_star:
        return zeta * offset
    return d_star * zeta * offset / distance


def obstacle_gaps_m(
    q_m: np.ndarray, obstacles: np.ndarray, robot_radius_m: float
) -> tuple[np.ndarray, np.ndarray]:
    """Gap D(q) to each obstacle and its gradient.

    Args:
        q_m: Robot position (x, y), metres.
        obstacles: Circles, shape (M, 3): centre x, centre y, radius, metres.
        robot_radius_m: Robot disc radius, metres.

    Returns:
        ``(gaps, unit_normals)``: gaps of shape (M,) in metres (negative inside an obstacle)
        and grad D of shape (M, 2), the unit vectors from each centre towards ``q_m``.
    """
    offsets = np.asarray(q_m, dtype=float)[None, :] - obstacles[:, :2]
    distances = np.linalg.norm(offsets, axis=1)
    normals = offsets / np.maximum(distances, 1e-12)[:, None]
    return distances - obstacles[:, 2] - robot_radius_m, normals


def repulsive_potential(
    q_m: np.ndarray, obstacles: np.ndarray, robot_radius_m: float, config: ApfConfig
) -> float:
    """Sum over obstacles of 0.5 eta (1/D - 1/Q*)^2 for D <= Q* (m^2/s).

    Raises:
        PlanningInputError: If ``q_m`` touches or is inside an inflated obstacle (D <= 0).

    >>> config = ApfConfig(repulsive_gain_m4_per_s=2.0, repulsive_influence_m=1.0)
    >>> repulsive_potential(np.array([1.5, 0.0]), np.array([[0.0, 0.0, 1.0]]), 0.0, config)
    1.0
    """
    gaps, _ = _checked_gaps(q_m, obstacles, robot_radius_m)
    active = gaps[gaps <= config.repulsive_influence_m]
    inverse = 1.0 / active - 1.0 / config.repulsive_influence_m
    return float(0.5 * config.repulsive_gain_m4_per_s * np.sum(inverse**2))


def repulsive_gradient(
    q_m: np.ndarray, obstacles: np.ndarray, robot_radius_m: float, config: ApfConfig
) -> np.ndarray:
    """Gradient of :func:`repulsive_potential`: sum of eta (1/Q* - 1/D) / D^2 grad D (m/s).

    Raises:
        PlanningInputError: If ``q_m`` touches or is inside an inflated obstacle (D <= 0).
    """
    gaps, normals = _checked_gaps(q_m, obstacles, robot_radius_m)
    return -repulsive_descent(
        gaps, normals, config.repulsive_gain_m4_per_s, config.repulsive_influence_m
    )


def repulsive_descent(
    gaps_m: np.ndarray, normals: np.ndarray, gain_m4_per_s: float, influence_m: float
) -> np.ndarray:
    """``-grad U_rep`` from the gaps D (m) and their gradients (unit normals, (M, 2)):
    the sum of eta (1/D - 1/Q*) / D^2 grad D over the obstacles with D <= Q* (m/s)."""
    active = gaps_m <= influence_m
    gap = gaps_m[active]
    weight = gain_m4_per_s * (1.0 / gap - 1.0 / influence_m) / gap**2
    return np.sum(weight[:, None] * normals[active], axis=0)


def potential(q_m: np.ndarray, scene: Scene, config: ApfConfig) -> float:
    """Total potential U = U_att + U_rep at ``q_m`` for ``scene`` (m^2/s)."""
    return attractive_potential(q_m, np.asarray(scene.goal), config) + repulsive_potential(
        q_m, scene.obstacle_array, scene.robot_radius_m, config
    )


def potential_gradient(q_m: np.ndarray, scene: Scene, config: ApfConfig) -> np.ndarray:
    """Gradient of :func:`potential` (m/s); the descent velocity is its negative."""
    return attractive_gradient(q_m, np.asarray(scene.goal), config) + repulsive_gradient(
        q_m, scene.obstacle_array, scene.robot_radius_m, config
    )


def plan_apf(
    scene: Scene, *, config: ApfConfig | None = None, escape: EscapeConfig | None = None
) -> ApfResult:
    """Descend the potential from ``scene.start`` towards ``scene.goal``.

    Args:
        scene: Start, goal and obstacles.
        config: Potential and descent parameters; defaults to ``ApfConfig()``.
        escape: Boundary-following escape parameters; ``None`` gives plain APF, which stops
            with ``ApfStatus.LOCAL_MINIMUM`` at the first local minimum.

    Returns:
        The path from the start (without the trapped descents that an escape backtracked
        from) with timestamps, the end status and the detected local minima.
    """
    config = config or ApfConfig()
    minima: list[np.ndarray] = []
    path = [np.asarray(scene.start, dtype=float)]
    lookahead = escape is not None and escape.rollout_choice
    status = _descend(path, minima, _Field(scene, config), escape, lookahead=lookahead)
    return ApfResult(
        path_m=np.array(path),
        times_s=config.time_step_s * np.arange(len(path), dtype=float),
        status=status,
        local_minima_m=np.array(minima).reshape(-1, 2),
    )


class _Field:
    """The scene and potential of one run, with the gaps of a position computed once."""

    def __init__(self, scene: Scene, config: ApfConfig) -> None:
        self.scene = scene
        self.config = config
        self.goal = np.asarray(scene.goal, dtype=float)
        self.obstacles = scene.obstacle_array

    def gaps(self, q_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return obstacle_gaps_m(q_m, self.obstacles, self.scene.robot_radius_m)

    def descent(self, q_m: np.ndarray, gaps: np.ndarray, normals: np.ndarray) -> np.ndarray:
        """``-grad U`` at ``q_m`` from its gaps (as :func:`potential_gradient`, m/s)."""
        config = self.config
        repulsive = -repulsive_descent(
            gaps, normals, config.repulsive_gain_m4_per_s, config.repulsive_influence_m
        )
        return -(attractive_gradient(q_m, self.goal, config) + repulsive)

    def step(self, velocity_mps: np.ndarray, gaps: np.ndarray) -> np.ndarray:
        """Step ``time_step_s * velocity``, speed clipped and at most half the nearest gap.

        The half-gap cap means a step can never jump through an obstacle surface.
        """
        config = self.config
        min_gap_m = float(np.min(gaps)) if len(gaps) else math.inf
        max_step_m = min(config.speed_limit_mps * config.time_step_s, 0.5 * min_gap_m)
        speed_mps = float(np.linalg.norm(velocity_mps))
        if speed_mps * config.time_step_s <= max_step_m:
            return velocity_mps * config.time_step_s
        return velocity_mps * (max_step_m / speed_mps)

    def violation(self, q_m: np.ndarray, gaps: np.ndarray) -> ApfStatus | None:
        """COLLISION or OUT_OF_BOUNDS if ``q_m`` (with these gaps) is not valid, else None."""
        if len(gaps) and float(np.min(gaps)) <= 0.0:
            return ApfStatus.COLLISION
        x_min, x_max, y_min, y_max = self.scene.bounds
        if not (x_min <= q_m[0] <= x_max and y_min <= q_m[1] <= y_max):
            return ApfStatus.OUT_OF_BOUNDS
        return None


def _descend(
    path: list[np.ndarray],
    minima: list[np.ndarray],
    field: _Field,
    escape: EscapeConfig | None,
    *,
    lookahead: bool,
    trap_m: np.ndarray | None = None,
    max_points: int | None = None,
    max_length_m: float = math.inf,
) -> ApfStatus:
    """Extend ``path`` (in place) by descent and escapes until the run ends; its status.

    With ``lookahead`` each escape is chosen by rollouts (:func:`_planned_escape`), else by
    :func:`_escape_detour`. A rollout passes the trap it starts from as ``trap_m`` and fails
    at a local minimum within ``revisit_radius_m`` of it. ``max_points`` bounds the path
    (default ``config.max_iterations + 1``); beyond ``max_length_m`` of added path the run
    ends with MAX_ITERATIONS.
    """
    config = field.config
    max_points = config.max_iterations + 1 if max_points is None else max_points
    descent_start = len(path) - 1
    gaps, normals = field.gaps(path[-1])
    length_m = 0.0
    while len(path) <= max_points - 1:
        q = path[-1]
        if np.linalg.norm(q - field.goal) <= config.goal_tolerance_m:
            return ApfStatus.REACHED
        velocity = field.descent(q, gaps, normals)
        if _is_local_minimum(path, descent_start, velocity, config):
            if escape is None or len(minima) >= escape.max_escapes:
                minima.append(q.copy())
                return ApfStatus.LOCAL_MINIMUM if escape is None else ApfStatus.ESCAPE_FAILED
            if trap_m is not None and np.linalg.norm(q - trap_m) <= escape.revisit_radius_m:
                return ApfStatus.ESCAPE_FAILED
            revisits = sum(bool(np.linalg.norm(q - m) <= escape.revisit_radius_m) for m in minima)
            minima.append(q.copy())
            begin = len(path) - 1
            detour = None
            if lookahead:
                begin, detour = _planned_escape(path, descent_start, minima, field, escape)
            if detour is None:
                begin = len(path) - 1
                detour = _escape_detour(q, revisits, field, escape, max_length_m - length_m)
            if detour is None:
                return ApfStatus.ESCAPE_FAILED
            length_m += path_length_m(np.array([path[begin], *detour]))
            del path[begin + 1 :]
            path.extend(detour)
            descent_start = len(path) - 1
            gaps, normals = field.gaps(path[-1])
            continue
        step = field.step(velocity, gaps)
        length_m += float(np.linalg.norm(step))
        if length_m > max_length_m:
            return ApfStatus.MAX_ITERATIONS
        path.append(q + step)
        gaps, normals = field.gaps(path[-1])
        violation = field.violation(path[-1], gaps)
        if violation is not None:
            return violation
    return ApfStatus.MAX_ITERATIONS


def _planned_escape(
    path: list[np.ndarray],
    descent_start: int,
    minima: list[np.ndarray],
    field: _Field,
    escape: EscapeConfig,
) -> tuple[int, list[np.ndarray] | None]:
    """The escape whose whole continuation to the goal is shortest: ``(begin, detour)``.

    Candidates: every start (the minimum ``path[-1]`` and the backtrack points of
    :func:`_backtrack_indices`) x every follow gap x both sides. Each detour is rolled out
    to the goal by descent with the :func:`_escape_detour` rule; the cost is the path
    from ``path[descent_start]`` to the start, the detour and the rollout. ``(begin, None)``
    if no rollout reaches the goal.
    """
    q_m = path[-1]
    config = field.config
    lengths = np.concatenate(
        ([0.0], np.cumsum(np.linalg.norm(np.diff(np.array(path[descent_start:]), axis=0), axis=1)))
    )
    best_m, best = math.inf, (len(path) - 1, None)
    for begin in (len(path) - 1, *_backtrack_indices(path, descent_start, field, escape)):
        for clearance_m in escape.follow_clearances_m:
            for side in (1.0, -1.0):
                before_m = lengths[begin - descent_start]
                detour = _follow_boundary(
                    path[begin], side, clearance_m, field, escape, best_m - before_m
                )
                if not detour:
                    continue
                cost_m = before_m + path_length_m(np.array([path[begin], *detour]))
                if cost_m >= best_m:
                    continue
                rollout = [detour[-1]]
                status = _descend(
                    rollout,
                    list(minima),
                    field,
                    escape,
                    lookahead=False,
                    trap_m=q_m,
                    max_points=config.max_iterations + 1 - begin - len(detour),
                    max_length_m=best_m - cost_m,
                )
                if status is not ApfStatus.REACHED:
                    continue
                cost_m += path_length_m(np.array(rollout)) + float(
                    np.linalg.norm(rollout[-1] - field.goal)
                )
                if cost_m < best_m:
                    best_m, best = cost_m, (begin, detour)
    return best


def _backtrack_indices(
    path: list[np.ndarray], descent_start: int, field: _Field, escape: EscapeConfig
) -> list[int]:
    """Where the current descent first came within each of ``backtrack_gaps_m`` of the trap.

    The trap is the union of the obstacles linked (closer than twice robot radius plus the
    first follow gap) to the obstacle nearest to the minimum ``path[-1]``.
    """
    if not escape.backtrack_gaps_m:
        return []
    obstacles, robot_m = field.obstacles, field.scene.robot_radius_m
    nearest = int(np.argmin(field.gaps(path[-1])[0]))
    trap = obstacles[_linked_obstacles(obstacles, nearest, robot_m + escape.follow_clearances_m[0])]
    descent = np.array(path[descent_start:])
    offsets = descent[:, None, :] - trap[None, :, :2]
    gaps = np.min(np.linalg.norm(offsets, axis=2) - trap[None, :, 2], axis=1) - robot_m
    indices = []
    for gap_m in escape.backtrack_gaps_m:
        inside = np.flatnonzero(gaps <= gap_m)
        index = descent_start + int(inside[0]) if len(inside) else len(path) - 1
        if index not in indices and index < len(path) - 1:
            indices.append(index)
    return indices


def _linked_obstacles(obstacles: np.ndarray, index: int, grow_m: float) -> np.ndarray:
    """Indices of the obstacles connected to ``index`` when every circle grows by ``grow_m``."""
    centres, radii = obstacles[:, :2], obstacles[:, 2] + grow_m
    distances = np.linalg.norm(centres[:, None, :] - centres[None, :, :], axis=2)
    linked = distances < radii[:, None] + radii[None, :]
    members, frontier = {index}, [index]
    while frontier:
        for other in np.flatnonzero(linked[frontier.pop()]).tolist():
            if other not in members:
                members.add(other)
                frontier.append(other)
    return np.array(sorted(members))


def _escape_detour(
    q_m: np.ndarray,
    revisits: int,
    field: _Field,
    escape: EscapeConfig,
    max_length_m: float = math.inf,
) -> list[np.ndarray] | None:
    """Shortest boundary-following detour at the first clearance where one succeeds.

    On a revisited trap (odd ``revisits``) the other side is taken if it also succeeds.
    Without obstacles there is no boundary to follow and None is returned.
    """
    if not len(field.obstacles):
        return None
    for clearance_m in escape.follow_clearances_m:
        detours = [
            detour
            for side in (1.0, -1.0)
            if (detour := _follow_boundary(q_m, side, clearance_m, field, escape, max_length_m))
        ]
        if detours:
            detours.sort(key=lambda detour: path_length_m(np.array(detour)))
            return detours[revisits % len(detours)]
    return None


def _follow_boundary(
    q_m: np.ndarray,
    side: float,
    clearance_m: float,
    field: _Field,
    escape: EscapeConfig,
    max_length_m: float = math.inf,
) -> list[np.ndarray] | None:
    """Positions of a boundary-following detour from ``q_m`` on ``side`` (+1 left, -1 right).

    Returns None if the detour collides, leaves the bounds, or exceeds ``max_follow_length_m``
    (or ``max_length_m`` if shorter) or ``config.max_iterations`` steps before the leave rule
    of the module docstring holds.
    """
    config, goal = field.config, field.goal
    if not len(field.obstacles):
        return None
    leave_distance_m = float(np.linalg.norm(q_m - goal)) - escape.leave_margin_m
    points: list[np.ndarray] = []
    length_m = 0.0
    q = q_m
    gaps, normals = field.gaps(q)
    limit_m = min(escape.max_follow_length_m, max_length_m)
    while length_m <= limit_m and len(points) < config.max_iterations:
        nearest = int(np.argmin(gaps))
        normal = normals[nearest]
        to_goal = goal - q
        distance_m = float(np.linalg.norm(to_goal))
        if distance_m <= config.goal_tolerance_m or (
            distance_m < leave_distance_m and float(to_goal @ normal) > 0.0
        ):
            return points
        correction = escape.clearance_gain_per_m * (clearance_m - gaps[nearest])
        direction = side * _rot90(normal) + np.clip(correction, -1.0, 1.0) * normal
        velocity = config.speed_limit_mps * direction / np.linalg.norm(direction)
        step = field.step(velocity, gaps)
        q = q + step
        length_m += float(np.linalg.norm(step))
        points.append(q)
        gaps, normals = field.gaps(q)
        if field.violation(q, gaps) is not None:
            return None
    return None


def _rot90(vector: np.ndarray) -> np.ndarray:
    return np.array([-vector[1], vector[0]])


def _is_local_minimum(
    path: list[np.ndarray], descent_start: int, velocity: np.ndarray, config: ApfConfig
) -> bool:
    """Small gradient, or a stall (no net motion) over the last ``stall_window_steps``.

    Only the steps since ``descent_start`` (the end of the last escape) count for a stall.
    """
    if float(np.linalg.norm(velocity)) < config.gradient_tolerance_mps:
        return True
    if len(path) - 1 - descent_start < config.stall_window_steps:
        return False
    net_motion_m = np.linalg.norm(path[-1] - path[-1 - config.stall_window_steps])
    return bool(net_motion_m < config.stall_radius_m)


def _checked_gaps(
    q_m: np.ndarray, obstacles: np.ndarray, robot_radius_m: float
) -> tuple[np.ndarray, np.ndarray]:
    gaps, normals = obstacle_gaps_m(q_m, obstacles, robot_radius_m)
    if np.any(gaps <= 0.0):
        index = int(np.argmin(gaps))
        raise PlanningInputError(
            f"position {tuple(np.asarray(q_m).tolist())} is inside obstacle {index} "
            f"inflated by the robot radius (gap {gaps[index]:.3f} m)"
        )
    return gaps, normals
