"""Configuration of one gait optimization: the problem (paper's constraints) and the solver.

All fields have SI units in their names. Loaded from YAML with
``pydrake.common.yaml.yaml_load_typed`` (keyword-only loader below).
"""

import dataclasses
import functools
import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path

from pydrake.common.yaml import yaml_load_typed

from cassie_model.builder import model_path
from cassie_model.cost import DEFAULT_POSTURE_WEIGHT

FORMULATION_VERSION = 7
"""Bumped whenever the transcription changes what a given configuration solves."""
LOBATTO_REVISION = 3
"""In the key of a Lobatto problem only; bumped whenever that transcription changes what it
solves (2: the phase bands of :data:`optimize.dircon.LOBATTO_PHASE_BAND`; 3: the friction
cones on the forces' Bezier control points)."""

SOLVERS = ("ipopt", "snopt")
HESSIANS = ("exact", "lbfgs")
SWING_FOOT_PITCH_READINGS = ("whole_swing", "touchdown")
COLD_STARTS = ("auto", "touchdown_first", "standing")
HERMITE_SIMPSON = "hermite_simpson"
"""The cubic transcription, the default until 2026-12-25 (files without a collocation field
are its)."""
COLLOCATIONS = (HERMITE_SIMPSON, "lobatto")
SPEED_RANGE_MPS = (-2.0, 2.0)
LATERAL_SPEED_RANGE_MPS = (-0.5, 0.5)
STEP_HEIGHT_RANGE_M = (-0.2, 0.2)
MIN_KNOTS = 5
GRID_AXES = {"speed_mps": 0.5, "lateral_speed_mps": 0.0, "step_height_m": 0.0}
"""The named axes of a gait space (:class:`GaitProblem` fields) with their defaults. An axis
other than speed at its default is left out of :meth:`GaitProblem.key`, so adding an axis
keeps every earlier key."""


WARM_START_FIELDS = ("primal_dual_warm_start", "warm_start_mu_init", "second_stage_mu_init",
                     "banded_stage_mu_init",
                     "warm_start_bound_push", "warm_start_mult_bound_push",
                     "warm_start_max_iterations")  # fmt: skip
""":class:`SolverConfig` fields that shape only a warm start (not in :meth:`GaitProblem.key`)."""
PATH_FIELDS = WARM_START_FIELDS + ("hessian", "compiled", "exact_mu_init", "print_level",
                                   "cold_start")  # fmt: skip
""":class:`SolverConfig` fields that change how a solve gets to its optimum, not the problem
(not in :meth:`GaitProblem.key`)."""


def full_grid_point(speed_mps: float, grid: dict[str, float]) -> dict[str, float]:
    """A stored gait's value on every :data:`GRID_AXES` axis: its ``grid`` (which may lack
    axes added later, or be empty in files written before the axes existed) with the
    defaults filled in and its speed."""
    return {**GRID_AXES, **grid, "speed_mps": float(speed_mps)}


class ConfigError(ValueError):
    """A configuration value outside what the formulation accepts."""


@dataclass
class SolverConfig:
    """Nonlinear-program solver settings."""

    name: str = "ipopt"
    """``ipopt`` (default) or ``snopt``, both in Drake's PyPI wheel."""
    hessian: str = "exact"
    """IPOPT's Hessian of the Lagrangian: ``exact`` (second derivatives of the CasADi twin
    of the transcription, :mod:`optimize.exact_nlp`) or ``lbfgs`` (IPOPT's limited-memory
    quasi-Newton approximation, first derivatives from Drake AutoDiff)."""
    compiled: bool = False
    """Exact Hessian: evaluate the CasADi functions as C compiled by gcc (cached on disk,
    :func:`optimize.exact_nlp.function_set`; the first solve of a transcription compiles
    for minutes) instead of in CasADi's virtual machine."""
    exact_mu_init: float = 1e-4
    """IPOPT's first barrier parameter ``mu_init`` in a cold exact-Hessian solve."""
    cold_start: str = "auto"
    """Exact-Hessian IPOPT, a solve with no gait to start from, under the whole-swing reading:
    ``touchdown_first`` solves the same problem with the touchdown-only reading from the
    standing guess, then this one from that optimum (primal-dual); ``standing`` starts from
    the standing guess; ``auto`` is ``standing`` under Lobatto collocation and
    ``touchdown_first`` under Hermite-Simpson, the start each converges best from
    (docs/benchmarks.md, sessions 7 and 21: under Lobatto the touchdown-only optimum leads
    +1 m/s to a poorer one). Under Lobatto a cold solve passes through the program without
    its phase bands too (``optimize.solver._cold_stages``). The ``lbfgs`` mode always starts
    directly: its second stage needs more iterations than a warm start's cap."""
    tolerance: float = 1e-6
    """Constraint and optimality tolerance (relative, solver units)."""
    max_iterations: int = 3000
    acceptable_cost_change: float = 1e-5
    """``lbfgs`` mode only: IPOPT also stops at a feasible point whose relative cost change
    stayed below this for 5 iterations (``acceptable_obj_change_tol``); 0 disables that. The
    exact mode stops at the tolerance alone."""
    objective_scale: float = 0.1
    """IPOPT's ``obj_scaling_factor``: the solver sees the cost (a few thousand N^2 m^2 s)
    times this (docs/benchmarks.md gives the runs that chose it)."""
    print_level: int = 0
    """Solver console output, 0 (none) to 5."""
    primal_dual_warm_start: bool = True
    """IPOPT, warm start from an IPOPT gait of the same transcription (knots, stance, step
    time): start from its decision vector and multipliers with ``warm_start_init_point``
    (a fraction of the iterations of its primal point alone, docs/benchmarks.md). False, or
    another gait: the primal-only warm start (the gait resampled at the knots)."""
    warm_start_mu_init: float = 1e-5
    """IPOPT's ``mu_init`` in a primal-dual warm start from a solved gait: a small barrier
    parameter, so that the solve starts near the given optimum rather than back at the
    default 0.1 (docs/benchmarks.md, session 13, "Warm-start barrier")."""
    second_stage_mu_init: float = 1e-4
    """IPOPT's ``mu_init`` in the second stage of a ``touchdown_first`` cold solve, started
    primal-dual from the touchdown-only optimum, which lies farther from its optimum than a
    neighbouring gait does."""
    banded_stage_mu_init: float = 1e-7
    """IPOPT's ``mu_init`` in the second stage of a cold Lobatto solve, started primal-dual
    from the optimum without the phase bands, which lies within the bands' width of its own
    (a few iterations; docs/benchmarks.md, session 21)."""
    warm_start_bound_push: float = 1e-6
    """IPOPT's ``warm_start_bound_push`` and ``warm_start_slack_bound_push`` in a
    primal-dual warm start: how far the start is moved inside its bounds."""
    warm_start_mult_bound_push: float = 1e-6
    """IPOPT's ``warm_start_mult_bound_push`` in a primal-dual warm start: how far the bound
    multipliers are moved away from zero."""
    warm_start_max_iterations: int = 200
    """IPOPT's iteration cap in a primal-dual warm start: a rare start that wanders is cut
    off as failed, and the library build retries that grid point cold."""


@dataclass
class GaitProblem:
    """One periodic walking step of the fixed-spring Cassie (the paper's figure 16)."""

    speed_mps: float = 0.5
    """Average sagittal velocity of the step (m/s), in [-2, 2]."""
    lateral_speed_mps: float = 0.0
    """Average lateral velocity (m/s, +y left), in [-0.5, 0.5]. A gait with lateral speed is
    not its own mirror image: its periodic unit is two steps, solved as a pair
    (:mod:`optimize.pair`, :func:`optimize.solver.solve_gait_pair`); the one-step
    transcription takes 0 only."""
    step_height_m: float = 0.0
    """Height each step lands above the last (m), in [-0.2, 0.2]: a periodic staircase, the
    state repeats mirrored and shifted by the step's length and this height."""
    lift_off_height_m: float | None = None
    """Height (m) of the tread the swing foot lifts off, above the stance foot; None: one
    step height below (``-step_height_m``, the periodic staircase). Set only for a step of a
    two-step unit whose steps rise differently (:func:`optimize.pair.stair_pattern_steps`),
    in [-0.2, 0.2]."""
    edge_x_m: float | None = None
    """x (m, step frame: the stance foot's front toe point at 0) of a stair edge that the
    swing foot crosses between its lift-off tread (:attr:`lift_off_m`, behind the edge) and
    its landing tread (:attr:`step_height_m`, ahead of it); None: no edge (a periodic gait
    on flat ground or its staircase). At every interior knot and Lobatto node both swing toe
    points keep, before the first of :attr:`edge_phases`, :attr:`edge_margin_m` behind the
    edge and above the lift-off tread; between the two, that margin above the higher tread;
    from the second on, that margin past the edge and above the landing tread. So the sole
    between the points never enters either tread's block."""
    edge_phases: list[float] = field(default_factory=lambda: [0.3, 0.7])
    """Phases of the step (0 < first < second < 1) at which the swing foot is over the edge:
    from the first it is above the higher tread, from the second past the edge."""
    edge_margin_m: float = 0.02
    """Distance (m) the swing toe points keep from the edge's riser and over its tread."""
    step_time_s: float = 0.4
    num_knots: int = 11
    """Collocation knots over the step (>= 5; odd under Lobatto collocation, so that mid-step
    is a knot). The default 11 keep every dense-grid row of the speed line under 1e-6 under
    Lobatto collocation (docs/benchmarks.md, sessions 20 and 21)."""
    refined_end_intervals: int = 2
    """Graded mesh: the first and last this many intervals are half as long as the others
    (lift-off and touchdown, where the motion changes fastest); 0 is the uniform mesh. With
    the default 11 knots and a 0.4 s step the regular interval is 50 ms and the end halves
    25 ms; the halves resolve the stance-foot drift, dynamics residual and forward-simulation
    error that a uniform mesh leaves at lift-off and touchdown (docs/benchmarks.md,
    "formulation 5")."""
    collocation: str = "lobatto"
    """The transcription between knots (:mod:`optimize.dircon`): ``hermite_simpson`` (cubic
    q per interval, the dynamics at knots and interval midpoints, first-order-hold torques) or
    ``lobatto`` (quintic Hermite q through each interval's knot positions, velocities and
    accelerations, the dynamics at the knots and at the two interior Lobatto points
    ``(1 -+ 1/sqrt(5)) / 2`` of every interval, where the torques are free: order 6 in place
    of 4, at fewer knots; it needs an odd knot count, so that mid-step is a knot). The knot
    count and cold start it was measured with: docs/benchmarks.md, sessions 20 and 21."""
    stance: str = "right"
    posture_weight: float = DEFAULT_POSTURE_WEIGHT
    """c in the cost ||u||^2 + c (torso and hip posture)^2 (N^2 m^2 / rad^2)."""
    friction_coefficient: float = 0.6
    swing_clearance_m: float = 0.15
    """Swing toe points' height at mid-step above the higher of the two treads, lower bound
    (m)."""
    min_foot_distance_m: float = 0.2
    """Horizontal distance between the feet's midpoints, lower bound (m)."""
    foot_distance_margin_m: float = 1e-4
    """How much more than ``min_foot_distance_m`` the collocation points keep (m). The paper's
    bound is strict ("> 0.2 m"); a passing swing foot rides on it, and between the points
    where it is imposed (knots, midpoints, :data:`~optimize.dircon.INTERVAL_TASK_PHASES`) the
    interpolated gap bends below them. The margin keeps the continuous motion above the
    bound itself."""
    pelvis_stance_distance_m: list[float] = field(default_factory=lambda: [0.5, 1.0])
    """Pelvis origin to stance-foot midpoint distance bounds (m)."""
    impact_vz_range_mps: list[float] = field(default_factory=lambda: [-1.0, 0.0])
    """Swing toe points' vertical velocity at touchdown (m/s); x and y are 0."""
    swing_foot_pitch: str = "whole_swing"
    """The paper's "absolute swing foot pitch = 0 rad": ``whole_swing`` (at every knot and
    interval midpoint of the swing, the table as written) or ``touchdown`` (only at the
    touchdown, where the landing holds it)."""
    lift_off_pitch_rate: bool = True
    """Whole-swing reading: also hold the swing foot's pitch rate at 0 at lift-off (the stance
    foot's right after the impact), which a pitch held at 0 through the swing implies there.
    Without it (formulation 4) the collocation leaves that one rate free and the gait hides it
    between the collocation points: it lands at -1 m/s, the impulse turns the lifting foot
    and the whip that undoes it is most of the forward-simulation drift. On this model every
    touchdown impulse turns the lifting foot, so a held pitch means an impulse-free touchdown,
    at 1.6 to 5.8 % more cost (docs/benchmarks.md, "formulation 5"). Free under the touchdown
    reading."""
    swing_pitch_rate: bool = False
    """Whole-swing reading: also hold the swing foot's pitch rate at 0 at every knot inside
    the swing, which a pitch held at 0 through the swing implies. With the pitch and its rate
    0 at both ends of an interval, the pitch along the interval's cubic has no error term of
    low order left between the collocation points; but with the torques first-order hold,
    the motion that keeps it there costs markedly more, and cold solves land in worse optima
    (docs/benchmarks.md, "Dense-grid violations, formulation 6"). The swing's end knots are
    left to the lift-off rate (knot 0, mirrored) and the touchdown velocity rows (the last
    knot). Free under the touchdown reading."""
    stance_width_m: float = 0.27
    """Lateral foot spacing of the initial guess (m); not a constraint."""
    solver: SolverConfig = field(default_factory=SolverConfig)

    def validate(self) -> "GaitProblem":
        """Check every field; return ``self``.

        Raises:
            ConfigError: naming the bad field and value.
        """
        lo, hi = SPEED_RANGE_MPS
        if not lo <= self.speed_mps <= hi:
            raise ConfigError(f"speed {self.speed_mps} m/s is outside [{lo}, {hi}] m/s")
        lo, hi = LATERAL_SPEED_RANGE_MPS
        if not lo <= self.lateral_speed_mps <= hi:
            raise ConfigError(f"lateral speed {self.lateral_speed_mps} m/s is outside "
                              f"[{lo}, {hi}] m/s")  # fmt: skip
        lo, hi = STEP_HEIGHT_RANGE_M
        if not lo <= self.step_height_m <= hi:
            raise ConfigError(f"step height {self.step_height_m} m is outside [{lo}, {hi}] m")
        if self.lift_off_height_m is not None and not lo <= self.lift_off_height_m <= hi:
            raise ConfigError(f"lift-off height {self.lift_off_height_m} m is outside "
                              f"[{lo}, {hi}] m")  # fmt: skip
        phases = list(self.edge_phases)
        if not (len(phases) == 2 and 0.0 < phases[0] < phases[1] < 1.0
                and self.edge_margin_m >= 0.0):  # fmt: skip
            raise ConfigError(f"edge phases {phases}: need 0 < first < second < 1, and edge "
                              f"margin {self.edge_margin_m} m >= 0")  # fmt: skip
        if self.edge_x_m is not None and self.step_height_m == self.lift_off_m:
            raise ConfigError(f"edge at x {self.edge_x_m} m: the lift-off and landing treads "
                              "are at one height, there is no edge between them")  # fmt: skip
        if self.num_knots < MIN_KNOTS:
            raise ConfigError(f"{self.num_knots} knots: at least {MIN_KNOTS} are needed")
        if not 0 <= 2 * self.refined_end_intervals <= self.num_knots - 1:
            raise ConfigError(
                f"{self.refined_end_intervals} refined end intervals: 0 or more, "
                f"at most half of the {self.num_knots - 1} intervals"
            )
        if self.step_time_s <= 0:
            raise ConfigError(f"step time {self.step_time_s} s must be positive")
        if self.stance not in ("left", "right"):
            raise ConfigError(f"stance {self.stance!r} must be 'left' or 'right'")
        if self.solver.name not in SOLVERS:
            raise ConfigError(f"unknown solver {self.solver.name!r}; choose {' or '.join(SOLVERS)}")
        if self.solver.hessian not in HESSIANS:
            raise ConfigError(f"unknown Hessian {self.solver.hessian!r}; choose "
                              f"{' or '.join(HESSIANS)}")  # fmt: skip
        if self.solver.cold_start not in COLD_STARTS:
            raise ConfigError(f"unknown cold start {self.solver.cold_start!r}; choose "
                              f"{' or '.join(COLD_STARTS)}")  # fmt: skip
        if not self.solver.objective_scale > 0:
            raise ConfigError(f"objective scale {self.solver.objective_scale} must be positive")
        if not (self.solver.warm_start_mu_init > 0 and self.solver.warm_start_bound_push > 0
                and self.solver.exact_mu_init > 0 and self.solver.second_stage_mu_init > 0
                and self.solver.banded_stage_mu_init > 0
                and self.solver.warm_start_mult_bound_push > 0
                and self.solver.warm_start_max_iterations > 0):  # fmt: skip
            raise ConfigError(
                "warm-start barrier parameter, bound pushes and iteration cap must be positive"
            )
        if self.swing_foot_pitch not in SWING_FOOT_PITCH_READINGS:
            raise ConfigError(f"swing foot pitch {self.swing_foot_pitch!r}: choose "
                              f"{' or '.join(SWING_FOOT_PITCH_READINGS)}")  # fmt: skip
        if self.collocation not in COLLOCATIONS:
            raise ConfigError(f"collocation {self.collocation!r}: choose "
                              f"{' or '.join(COLLOCATIONS)}")  # fmt: skip
        if self.collocation == "lobatto" and self.num_knots % 2 == 0:
            raise ConfigError(f"{self.num_knots} knots: Lobatto collocation needs an odd "
                              "count (mid-step is a knot)")  # fmt: skip
        if self.foot_distance_margin_m < 0:
            raise ConfigError(f"foot distance margin {self.foot_distance_margin_m} m must be "
                              ">= 0")  # fmt: skip
        if self.friction_coefficient <= 0 or self.posture_weight < 0:
            raise ConfigError("friction coefficient must be positive, posture weight >= 0")
        return self

    def grid_point(self) -> dict[str, float]:
        """The problem's value on every :data:`GRID_AXES` axis."""
        return {name: float(getattr(self, name)) for name in GRID_AXES}

    @property
    def lift_off_m(self) -> float:
        """Height (m, world z) of the tread the swing foot lifts off (:attr:`lift_off_height_m`,
        by default one step height below the stance foot)."""
        return -self.step_height_m if self.lift_off_height_m is None else self.lift_off_height_m

    @property
    def swing_floor_m(self) -> float:
        """Lowest height (m, world z) the swing toe points may take between lift-off and
        touchdown: the lowest of the stance tread and the two treads they move between (0 on
        flat ground)."""
        return min(0.0, self.step_height_m, self.lift_off_m)

    @property
    def mid_step_floor_m(self) -> float:
        """Height (m, world z) that the swing toe points clear at mid-step: the clearance
        above the higher of the stance and the landing tread."""
        return self.swing_clearance_m + max(0.0, self.step_height_m)

    @property
    def foot_distance_floor_m(self) -> float:
        """Lower bound (m) of the feet's horizontal distance at the collocation points: the
        paper's bound with :attr:`foot_distance_margin_m`."""
        return self.min_foot_distance_m + self.foot_distance_margin_m

    def key(self) -> str:
        """Hash (hex, 16 chars) of everything that decides the solution, formulation included.

        The robot model is in it as the SHA-256 of the fixed-spring URDF that the
        transcription reads. Left out: the console output, the Hessian mode and the warm-start
        settings, which, like the initial guess itself (not part of the problem), only change
        how a solve reaches its optimum. So is every :data:`GRID_AXES` axis at its default
        value, and the collocation when it is Hermite-Simpson, so that the keys of problems
        that do not use an axis or the later transcription stay as they were.
        """
        payload = dataclasses.asdict(self)
        for name in PATH_FIELDS:
            payload["solver"].pop(name)
        for name, default in GRID_AXES.items():
            if name != "speed_mps" and payload[name] == default:
                payload.pop(name)
        if payload["lift_off_height_m"] is None:  # the keys from before these fields
            payload.pop("lift_off_height_m")
        if payload["edge_x_m"] is None:
            for name in ("edge_x_m", "edge_phases", "edge_margin_m"):
                payload.pop(name)
        if payload["collocation"] == HERMITE_SIMPSON:  # the keys from before the choice
            payload.pop("collocation")
        else:
            payload["lobatto_revision"] = LOBATTO_REVISION
        payload["formulation_version"] = FORMULATION_VERSION
        payload["model_sha256"] = _model_digest()
        text = json.dumps(payload, sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:16]


@functools.cache
def _model_digest() -> str:
    return hashlib.sha256(model_path("fixed").read_bytes()).hexdigest()


def load_problem(*, path: Path) -> GaitProblem:
    """Read a :class:`GaitProblem` from YAML (unknown keys are an error) and validate it."""
    return yaml_load_typed(schema=GaitProblem, filename=str(path)).validate()


def problem_from(path: Path | None) -> GaitProblem:
    """The problem in YAML file ``path``, or the default problem for None.

    Raises:
        ConfigError: the file cannot be read or holds a bad problem (the message names it).
    """
    if path is None:
        return GaitProblem()
    try:
        return load_problem(path=path)
    except (OSError, RuntimeError, ValueError) as e:
        raise ConfigError(f"cannot read config {path}: {e}") from None
