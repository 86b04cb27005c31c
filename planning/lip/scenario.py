"""Scenario configuration (dataclasses) and its validated YAML loader.

A scenario file has the sections below; every section and every field except ``steps`` may be
left out to take the Cassie default shown. Unknown keys are rejected.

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
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any, Literal, get_args

import yaml

from planning.errors import PlanningInputError
from planning.lip.footsteps import Side, StepRow

SCENARIO_DIR = Path(__file__).resolve().parent / "scenarios"
SHIPPED_SCENARIOS = ("straight", "turn", "stairs")
ComStart = Literal["walk_primitive", "given"]


def _finite(where: str, value: float) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise PlanningInputError(f"{where} must be a finite number, got {value!r}")


def _positive(where: str, value: float) -> None:
    _finite(where, value)
    if value <= 0.0:
        raise PlanningInputError(f"{where} must be > 0, got {value!r}")


def _non_negative(where: str, value: float) -> None:
    _finite(where, value)
    if value < 0.0:
        raise PlanningInputError(f"{where} must be >= 0, got {value!r}")


def _xy(where: str, value: Sequence[float]) -> None:
    if not isinstance(value, (tuple, list)) or len(value) != 2:
        raise PlanningInputError(f"{where} must be a pair [x, y], got {value!r}")
    for axis, component in zip("xy", value, strict=True):
        _finite(f"{where}[{axis}]", component)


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
        _positive("pendulum.com_height_m", self.com_height_m)
        _positive("pendulum.support_time_s", self.support_time_s)
        _positive("pendulum.gravity_mps2", self.gravity_mps2)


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
        _finite("initial.heading_deg", self.heading_deg)
        _finite("initial.ground_height_m", self.ground_height_m)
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
        _positive("foot_placement.weight_position", self.weight_position)
        _positive("foot_placement.weight_velocity", self.weight_velocity)


@dataclass(frozen=True)
class SwingConfig:
    """Swing-foot parameters.

    Attributes:
        clearance_m: Apex height above the higher of lift-off and touch-down ground, metres.
    """

    clearance_m: float = 0.15

    def __post_init__(self) -> None:
        _non_negative("swing.clearance_m", self.clearance_m)


@dataclass(frozen=True)
class LimitsConfig:
    """Physical limits the plan must respect.

    Attributes:
        max_leg_length_m: Longest distance from the hip (taken at the CoM) to a foot, metres.
    """

    max_leg_length_m: float = 1.0

    def __post_init__(self) -> None:
        _positive("limits.max_leg_length_m", self.max_leg_length_m)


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
        _finite("output.sample_period_s", self.sample_period_s)
        if self.sample_period_s < 1e-3:
            raise PlanningInputError(
                f"output.sample_period_s must be >= 0.001 s, got {self.sample_period_s!r}"
            )
        fps = self.animation_fps
        if isinstance(fps, bool) or not isinstance(fps, int) or not 1 <= fps <= 50:
            raise PlanningInputError(f"output.animation_fps must be an integer 1..50, got {fps!r}")


@dataclass(frozen=True)
class Scenario:
    """A complete walking-pattern request.

    Attributes:
        name: Scenario name, used for output file names.
        steps: The step-parameter table, rows 1..N (at least one row).
        description: Free text.
        pendulum: LIP parameters.
        initial: State at t = 0.
        foot_placement: Weights of the foot-placement cost.
        swing: Swing-foot parameters.
        limits: Physical limits.
        output: Output sampling.
    """

    name: str
    steps: tuple[StepRow, ...]
    description: str = ""
    pendulum: PendulumConfig = field(default_factory=PendulumConfig)
    initial: InitialState = field(default_factory=InitialState)
    foot_placement: FootPlacementWeights = field(default_factory=FootPlacementWeights)
    swing: SwingConfig = field(default_factory=SwingConfig)
    limits: LimitsConfig = field(default_factory=LimitsConfig)
    output: OutputConfig = field(default_factory=OutputConfig)

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not re.fullmatch(r"[A-Za-z0-9_.-]+", self.name):
            raise PlanningInputError(
                f"name must be letters, digits, '_', '.' or '-' (it names files), got {self.name!r}"
            )
        if not isinstance(self.description, str):
            raise PlanningInputError(f"description must be a string, got {self.description!r}")
        if not self.steps:
            raise PlanningInputError("steps must hold at least one row")
        for n, row in enumerate(self.steps, start=1):
            for item in fields(StepRow):
                _finite(f"steps[n={n}].{item.name}", getattr(row, item.name))
            _non_negative(f"steps[n={n}].sy_m", row.sy_m)
        if self.pendulum.com_height_m >= self.limits.max_leg_length_m:
            raise PlanningInputError(
                f"pendulum.com_height_m = {self.pendulum.com_height_m} m must be below "
                f"limits.max_leg_length_m = {self.limits.max_leg_length_m} m"
            )

    @property
    def initial_heading_rad(self) -> float:
        """Heading of footstep 0, radians."""
        return math.radians(self.initial.heading_deg)


_STEP_COLUMNS = ("sx_m", "sy_m", "s_theta_deg", "ground_height_m")


def _mapping(where: str, value: Any) -> Mapping[str, Any]:
    if value is None:
        return {}
    if not isinstance(value, Mapping):
        raise PlanningInputError(f"{where} must be a mapping, got {value!r}")
    return value


def _section(cls: type, where: str, raw: Any, convert: Mapping[str, Callable[[Any], Any]]) -> Any:
    """Build the dataclass ``cls`` from the mapping ``raw``, rejecting unknown keys."""
    data = _mapping(where, raw)
    known = {f.name for f in fields(cls)}
    for key in data:
        if key not in known:
            raise PlanningInputError(f"unknown key {where}.{key} (expected one of {sorted(known)})")
    return cls(**{key: convert.get(key, lambda v: v)(value) for key, value in data.items()})


def _pair(value: Any) -> Any:
    return tuple(value) if isinstance(value, list) else value


def _steps(raw: Any, initial_ground_m: float) -> tuple[StepRow, ...]:
    data = _mapping("steps", raw)
    for key in data:
        if key not in _STEP_COLUMNS:
            raise PlanningInputError(f"unknown key steps.{key} (expected one of {_STEP_COLUMNS})")
    for key in ("sx_m", "sy_m"):
        if key not in data:
            raise PlanningInputError(f"steps.{key} is missing")
    columns: dict[str, list[Any]] = {}
    for key, value in data.items():
        if not isinstance(value, list) or not value:
            raise PlanningInputError(f"steps.{key} must be a non-empty list, got {value!r}")
        columns[key] = value
    count = len(columns["sx_m"])
    for key, column in columns.items():
        if len(column) != count:
            raise PlanningInputError(
                f"steps.{key} has {len(column)} entries, steps.sx_m has {count}"
            )
        for n, entry in enumerate(column, start=1):
            _finite(f"steps.{key}[n={n}]", entry)
    turns = columns.get("s_theta_deg", [0.0] * count)
    grounds = columns.get("ground_height_m", [initial_ground_m] * count)
    return tuple(
        StepRow(float(sx), float(sy), math.radians(turn), float(ground))
        for sx, sy, turn, ground in zip(
            columns["sx_m"], columns["sy_m"], turns, grounds, strict=True
        )
    )


def scenario_from_dict(data: Any, *, default_name: str) -> Scenario:
    """Build a validated :class:`Scenario` from parsed YAML.

    Args:
        data: The parsed document (a mapping).
        default_name: Name used when the document has no ``name``.

    Raises:
        PlanningInputError: Naming the first bad key or value.
    """
    top = _mapping("scenario", data)
    sections = {
        "name",
        "description",
        "pendulum",
        "initial",
        "steps",
        "foot_placement",
        "swing",
        "limits",
        "output",
    }
    for key in top:
        if key not in sections:
            raise PlanningInputError(f"unknown key {key} (expected one of {sorted(sections)})")
    if "steps" not in top:
        raise PlanningInputError("steps is missing")
    pair_fields = {"support_foot_xy_m", "swing_foot_xy_m", "com_xy_m", "com_velocity_xy_mps"}
    initial = _section(
        InitialState, "initial", top.get("initial"), dict.fromkeys(pair_fields, _pair)
    )
    return Scenario(
        name=top.get("name", default_name),
        description=top.get("description", ""),
        pendulum=_section(PendulumConfig, "pendulum", top.get("pendulum"), {}),
        initial=initial,
        steps=_steps(top["steps"], initial.ground_height_m),
        foot_placement=_section(
            FootPlacementWeights, "foot_placement", top.get("foot_placement"), {}
        ),
        swing=_section(SwingConfig, "swing", top.get("swing"), {}),
        limits=_section(LimitsConfig, "limits", top.get("limits"), {}),
        output=_section(OutputConfig, "output", top.get("output"), {}),
    )


def load_scenario(*, path: str | os.PathLike[str]) -> Scenario:
    """Load and validate a scenario YAML file (``yaml.safe_load``).

    Args:
        path: The YAML file.

    Raises:
        PlanningInputError: If the file cannot be read or parsed, or a value is invalid; the
            message starts with ``path``.
    """
    source = Path(path)
    try:
        data = yaml.safe_load(source.read_text(encoding="utf-8"))
        return scenario_from_dict(data, default_name=source.stem)
    except OSError as error:
        raise PlanningInputError(f"{source}: cannot read ({error.strerror})") from None
    except UnicodeDecodeError as error:
        raise PlanningInputError(
            f"{source}: not UTF-8 text (byte {error.start}: {error.reason})"
        ) from None
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise PlanningInputError(f"{source}: invalid YAML{where}") from None
    except PlanningInputError as error:
        raise PlanningInputError(f"{source}: {error}") from None


def resolve_scenario_path(*, spec: str) -> Path:
    """Return the file of a shipped scenario name (``straight``, ...) or of a YAML path."""
    if spec in SHIPPED_SCENARIOS:
        return SCENARIO_DIR / f"{spec}.yaml"
    return Path(spec)
