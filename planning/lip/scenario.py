"""Scenario configuration (dataclasses) and its validated YAML loader.

A scenario file has the sections below; every section and every field except ``steps`` (and
its ``sx_m`` and ``sy_m``) may be left out to take the Cassie default shown. The keys are the
field names of :class:`ScenarioFile` and its sections, read with ``yaml_load_typed``
(:func:`common.config.load_config`); unknown keys and values of the wrong type are rejected.

.. code-block:: yaml

    name: straight
    description: free text
    pendulum: {com_height_m: 0.85, support_time_s: 0.4, gravity_mps2: 9.81}
    initial:
      first_support: right          # side of footstep 0, the support foot of phase 0
      support_foot_xy_m: [0.0, 0.0] # footstep 0, world
      swing_foot_xy_m: [0.0, 0.2]   # foot lifted in phase 0; omit: beside footstep 0
      heading_deg: 0.0              # heading of footstep 0 (and of the initial swing foot)
      ground_height_m: 0.0          # ground under both initial feet
      com_start: walk_primitive     # or: given, with the two fields below
      com_xy_m: [0.0, 0.0]          # CoM at t = 0, world; its height is zc above the ground
      com_velocity_xy_mps: [0.0, 0.0]
    steps:                          # the paper's step-parameter table, one column per row n
      sx_m: [0.0, 0.3, 0.3, 0.3, 0.0]
      sy_m: [0.2, 0.2, 0.2, 0.2, 0.2]
      s_theta_deg: [0, 0, 0, 0, 0]  # heading increments; omit: all 0
      ground_height_m: [0, 0, 0, 0, 0]  # world ground height per footstep; omit: all initial
    foot_placement: {weight_position: 10.0, weight_velocity: 1.0}   # a, b of N
    swing: {clearance_m: 0.15}
    limits: {max_leg_length_m: 1.0}
    output: {sample_period_s: 0.01, animation_fps: 20}

Defaults: ``zc = 0.85 m`` (Cassie's standing CoM height is about 0.874 m), ``Tsup = 0.4 s``
(the step time of Cassie's gait library), weights ``a = 10, b = 1`` (Kajita's example),
clearance 0.15 m (the gait library's mid-step clearance), leg reach 1.0 m from hip to foot.
The initial CoM state and the first support foot change the whole plan: they are explicit.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any, Literal, get_args

from common.config import check_number, load_config
from planning.errors import PlanningInputError, require_numbers
from planning.lip.footsteps import Side, StepRow

SCENARIO_DIR = Path(__file__).resolve().parent / "scenarios"
SHIPPED_SCENARIOS = ("straight", "turn", "stairs")
ComStart = Literal["walk_primitive", "given"]


def _xy(where: str, value: Any) -> None:
    if not isinstance(value, (tuple, list)) or len(value) != 2:
        raise PlanningInputError(f"{where} must be a pair [x, y], got {value!r}")
    for axis, component in zip("xy", value, strict=True):
        check_number(f"{where}[{axis}]", component, positive=None, error=PlanningInputError)


@dataclass(frozen=True)
class PendulumConfig:
    """LIP parameters.

    Attributes:
        com_height_m: ``zc``, height of the CoM constraint plane above the stance foot, metres.
        support_time_s: ``Tsup``, duration of every support phase, seconds.
        gravity_mps2: Gravitational acceleration ``g``, m/s^2.
    """

    com_height_m: float = 0.85
    support_time_s: float = 0.4
    gravity_mps2: float = 9.81

    def __post_init__(self) -> None:
        require_numbers(self, [f.name for f in fields(self)], positive=True, where="pendulum")


@dataclass(frozen=True)
class InitialState:
    """State at t = 0 (world frame).

    Attributes:
        first_support: Side of footstep 0, the support foot of the first phase.
        support_foot_xy_m: Footstep 0, metres.
        swing_foot_xy_m: Foot lifted during the first phase, metres; ``None`` puts it beside
            footstep 0 at the first row's width ``s_y^(1)``, across the initial heading.
        heading_deg: Heading of both initial feet, degrees, counter-clockwise from world x.
        ground_height_m: Ground height under both initial feet, metres.
        com_start: ``"walk_primitive"``: the CoM starts on the walk primitive of phase 0
            (``(-xbar, ybar)`` about footstep 0 with velocity ``(vxbar, -vybar)``, rotated by
            the first row's heading), a steady gait entry; ``"given"``: it starts at
            ``com_xy_m`` with ``com_velocity_xy_mps`` (both required then, e.g. the CoM at
            rest over footstep 0 as in Kajita's example).
        com_xy_m: CoM position at t = 0 for ``"given"``, metres (height ``zc`` above ground).
        com_velocity_xy_mps: CoM horizontal velocity at t = 0 for ``"given"``, m/s.
    """

    first_support: Side = "right"
    support_foot_xy_m: tuple[float, float] = (0.0, 0.0)
    swing_foot_xy_m: tuple[float, float] | None = None
    heading_deg: float = 0.0
    ground_height_m: float = 0.0
    com_start: ComStart = "walk_primitive"
    com_xy_m: tuple[float, float] | None = None
    com_velocity_xy_mps: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        if self.first_support not in get_args(Side):
            raise PlanningInputError(
                f"initial.first_support must be 'left' or 'right', got {self.first_support!r}"
            )
        _xy("initial.support_foot_xy_m", self.support_foot_xy_m)
        if self.swing_foot_xy_m is not None:
            _xy("initial.swing_foot_xy_m", self.swing_foot_xy_m)
        require_numbers(self, ("heading_deg", "ground_height_m"), positive=None, where="initial")
        if self.com_start not in get_args(ComStart):
            raise PlanningInputError(
                f"initial.com_start must be one of {get_args(ComStart)}, got {self.com_start!r}"
            )
        for key in ("com_xy_m", "com_velocity_xy_mps"):
            value = getattr(self, key)
            if self.com_start == "given":
                _xy(f"initial.{key}", value)
            elif value is not None:
                raise PlanningInputError(
                    f"initial.{key} = {value!r} needs initial.com_start: given"
                )


@dataclass(frozen=True)
class FootPlacementWeights:
    """Weights of ``N = a (x^d - x_f)^2 + b (v^d - v_f)^2``.

    Attributes:
        weight_position: ``a`` (> 0), on the squared position error (m^2).
        weight_velocity: ``b`` (> 0), on the squared velocity error ((m/s)^2).
    """

    weight_position: float = 10.0
    weight_velocity: float = 1.0

    def __post_init__(self) -> None:
        require_numbers(self, [f.name for f in fields(self)], positive=True, where="foot_placement")


@dataclass(frozen=True)
class SwingConfig:
    """Swing-foot parameters.

    Attributes:
        clearance_m: Apex height above the higher of lift-off and touch-down ground, metres.
    """

    clearance_m: float = 0.15

    def __post_init__(self) -> None:
        require_numbers(self, ["clearance_m"], positive=False, where="swing")


@dataclass(frozen=True)
class LimitsConfig:
    """Physical limits the plan must respect.

    Attributes:
        max_leg_length_m: Longest distance from the hip (taken at the CoM) to a foot, metres.
    """

    max_leg_length_m: float = 1.0

    def __post_init__(self) -> None:
        require_numbers(self, ["max_leg_length_m"], positive=True, where="limits")


@dataclass(frozen=True)
class OutputConfig:
    """Output sampling.

    Attributes:
        sample_period_s: Period of the trajectory samples in the JSON and plots, seconds
            (at least 1 ms).
        animation_fps: Frames per second of the GIF, 1 to 50 (frames are spaced by 1 / fps
            of plan time, so the animation plays in real time).
    """

    sample_period_s: float = 0.01
    animation_fps: int = 20

    def __post_init__(self) -> None:
        require_numbers(self, ["sample_period_s"], positive=None, where="output")
        if self.sample_period_s < 1e-3:
            raise PlanningInputError(
                f"output.sample_period_s must be >= 0.001 s, got {self.sample_period_s!r}"
            )
        fps = self.animation_fps
        if isinstance(fps, bool) or not isinstance(fps, int) or not 1 <= fps <= 50:
            raise PlanningInputError(f"output.animation_fps must be an integer 1..50, got {fps!r}")


@dataclass(frozen=True)
class ScenarioSettings:
    """The sections of a scenario besides its name and steps.

    Attributes:
        description: Free text.
        pendulum: LIP parameters.
        initial: State at t = 0.
        foot_placement: Weights of the foot-placement cost.
        swing: Swing-foot parameters.
        limits: Physical limits.
        output: Output sampling.
    """

    description: str = ""
    pendulum: PendulumConfig = field(default_factory=PendulumConfig)
    initial: InitialState = field(default_factory=InitialState)
    foot_placement: FootPlacementWeights = field(default_factory=FootPlacementWeights)
    swing: SwingConfig = field(default_factory=SwingConfig)
    limits: LimitsConfig = field(default_factory=LimitsConfig)
    output: OutputConfig = field(default_factory=OutputConfig)

    def __post_init__(self) -> None:
        if not isinstance(self.description, str):
            raise PlanningInputError(f"description must be a string, got {self.description!r}")
        if self.pendulum.com_height_m >= self.limits.max_leg_length_m:
            raise PlanningInputError(
                f"pendulum.com_height_m = {self.pendulum.com_height_m} m must be below "
                f"limits.max_leg_length_m = {self.limits.max_leg_length_m} m"
            )


@dataclass(frozen=True, kw_only=True)
class Scenario(ScenarioSettings):
    """A complete walking-pattern request: the settings (:class:`ScenarioSettings`), a name and
    the step rows.

    Attributes:
        name: Scenario name, used for output file names.
        steps: The step-parameter table, rows 1..N (at least one row).
    """

    name: str
    steps: tuple[StepRow, ...]

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not re.fullmatch(r"[A-Za-z0-9_.-]+", self.name):
            raise PlanningInputError(
                f"name must be letters, digits, '_', '.' or '-' (it names files), got {self.name!r}"
            )
        super().__post_init__()
        if not self.steps:
            raise PlanningInputError("steps must hold at least one row")
        for n, row in enumerate(self.steps, start=1):
            require_numbers(row, [f.name for f in fields(StepRow)], positive=None,
                            where=f"steps[n={n}]")  # fmt: skip
            require_numbers(row, ["sy_m"], positive=False, where=f"steps[n={n}]")

    @property
    def initial_heading_rad(self) -> float:
        """Heading of footstep 0, radians."""
        return math.radians(self.initial.heading_deg)


@dataclass(frozen=True)
class StepTable:
    """The step-parameter table as a file writes it: one list per parameter, entry n - 1 of
    each for row n (all of one length).

    Attributes:
        sx_m: Step lengths ``s_x``, metres.
        sy_m: Step widths ``s_y`` (>= 0), metres.
        s_theta_deg: Heading increments, degrees; None: all 0.
        ground_height_m: World ground height under each footstep, metres; None: all at the
            initial ground height.
    """

    sx_m: tuple[float, ...]
    sy_m: tuple[float, ...]
    s_theta_deg: tuple[float, ...] | None = None
    ground_height_m: tuple[float, ...] | None = None

    def __post_init__(self) -> None:
        columns = {f.name: getattr(self, f.name) for f in fields(self)}
        count = len(self.sx_m)
        for key, column in columns.items():
            if column is None:
                continue
            if not column:
                raise PlanningInputError(f"steps.{key} must be a non-empty list, got []")
            if len(column) != count:
                raise PlanningInputError(
                    f"steps.{key} has {len(column)} entries, steps.sx_m has {count}"
                )
            for n, entry in enumerate(column, start=1):
                check_number(f"steps.{key}[n={n}]", entry, positive=None,
                             error=PlanningInputError)  # fmt: skip

    def rows(self, initial_ground_m: float) -> tuple[StepRow, ...]:
        """The rows 1..N, headings in radians."""
        count = len(self.sx_m)
        turns = self.s_theta_deg or (0.0,) * count
        grounds = self.ground_height_m or (initial_ground_m,) * count
        return tuple(
            StepRow(float(sx), float(sy), math.radians(turn), float(ground))
            for sx, sy, turn, ground in zip(self.sx_m, self.sy_m, turns, grounds, strict=True)
        )


@dataclass(frozen=True, kw_only=True)
class ScenarioFile(ScenarioSettings):
    """A scenario file (the module docstring): the settings, the step table and an optional
    name.

    Attributes:
        steps: The step-parameter table.
        name: Scenario name; None takes the file's stem.
    """

    steps: StepTable
    name: str | None = None

    def scenario(self, *, default_name: str) -> Scenario:
        """The :class:`Scenario`, named ``default_name`` if the file gives no name."""
        settings = {f.name: getattr(self, f.name) for f in fields(ScenarioSettings)}
        return Scenario(
            name=default_name if self.name is None else self.name,
            steps=self.steps.rows(self.initial.ground_height_m),
            **settings,
        )


def scenario_from_dict(data: Any, *, default_name: str) -> Scenario:
    """Build a validated :class:`Scenario` from parsed YAML.

    Args:
        data: The parsed document (a mapping).
        default_name: Name used when the document has no ``name``.

    Raises:
        PlanningInputError: Naming the first bad key or value.
    """
    document = load_config(ScenarioFile, document=data, error=PlanningInputError, what="scenario")
    try:
        return document.scenario(default_name=default_name)
    except PlanningInputError as error:
        raise PlanningInputError(f"scenario: {error}") from None


def load_scenario(*, path: str | os.PathLike[str]) -> Scenario:
    """Load and validate a scenario YAML file (:class:`ScenarioFile`, UTF-8).

    Args:
        path: The YAML file.

    Raises:
        PlanningInputError: If the file cannot be read or parsed, a key is unknown or missing,
            or a value is invalid; the message starts with ``path`` (or is ``cannot read``).
    """
    source = Path(path)
    document = load_config(ScenarioFile, path=source, error=PlanningInputError)
    try:
        return document.scenario(default_name=source.stem)
    except PlanningInputError as error:
        raise PlanningInputError(f"{source}: {error}") from None


def resolve_scenario_path(*, spec: str) -> Path:
    """Return the file of a shipped scenario name (``straight``, ...) or of a YAML path."""
    if spec in SHIPPED_SCENARIOS:
        return SCENARIO_DIR / f"{spec}.yaml"
    return Path(spec)
