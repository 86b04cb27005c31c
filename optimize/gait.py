"""The ``Gait`` record: one optimized step with its problem, solver report and validation.

Stored as two files with a common stem: ``<stem>.yaml`` (metadata, problem, costs, solver,
validation) and ``<stem>.npz`` (arrays, loaded with ``allow_pickle=False``). Both are written
atomically, the arrays first, so a reader never finds metadata without its arrays.

An IPOPT gait also keeps the solver's final point for a primal-dual warm start of a
neighbouring speed (:data:`SOLVER_ARRAY_FIELDS`: the decision vector and the constraint and
bound multipliers, in the transcription's variable and constraint order). SNOPT gaits, and
files written before these arrays existed, have them empty.
"""

from __future__ import annotations

import dataclasses
import io
from dataclasses import dataclass, field, fields
from pathlib import Path

import numpy as np
import yaml
from pydrake.common.yaml import yaml_load_typed

from common.cli import atomic_write_bytes, atomic_write_text
from optimize.config import HERMITE_SIMPSON, GaitProblem

SOLVER_ARRAY_FIELDS = ("decision", "mult_g", "mult_x_L", "mult_x_U")
"""Optional arrays (empty when absent): IPOPT's final decision vector (solver scaling) and
its constraint, variable lower-bound and upper-bound multipliers."""


def _empty() -> np.ndarray:
    return np.zeros(0)


@dataclass
class Gait:
    """One periodic step (SI units, world frame; rows of the arrays are knots or interior
    collocation nodes: Hermite-Simpson's interval midpoints, or Lobatto's two points per
    interval, :attr:`optimize.dircon.StepTranscription.node_phases`)."""

    problem: GaitProblem
    status: str
    """``solved`` or ``failed``."""
    solver: str
    solver_status: str
    iterations: int
    solve_time_s: float
    dynamics_time_s: float
    """Wall time spent in the Python constraint evaluators (dynamics and kinematics)."""
    cost: dict[str, float]
    """``total``, ``torque`` and ``posture`` (N^2 m^2 s), the paper's cost."""
    times_s: np.ndarray
    q: np.ndarray
    v: np.ndarray
    a: np.ndarray
    u: np.ndarray
    lam: np.ndarray
    qc: np.ndarray
    vc: np.ndarray
    ac: np.ndarray
    lamc: np.ndarray
    gam: np.ndarray
    v_post: np.ndarray
    impulse: np.ndarray
    uc: np.ndarray = field(default_factory=_empty)
    """Motor torques at the interior collocation nodes (N m; Lobatto collocation, whose
    torques are free there); empty under Hermite-Simpson (first-order hold) and in older
    files."""
    validation: dict = field(default_factory=dict)
    initial_guess: str = ""
    """How the solve started: ``cold`` (standing-pose guess), ``warm-primal`` (another gait
    resampled at the knots) or ``warm-primal-dual`` (another gait's decision vector and
    multipliers, IPOPT's warm-start options); empty in older files."""
    decision: np.ndarray = field(default_factory=_empty)
    """IPOPT's final decision vector, in the solver's variable order and scaling."""
    mult_g: np.ndarray = field(default_factory=_empty)
    """IPOPT's constraint multipliers (constraint order of :class:`optimize.nlp.ProgramNlp`)."""
    mult_x_L: np.ndarray = field(default_factory=_empty)
    """IPOPT's variable lower-bound multipliers."""
    mult_x_U: np.ndarray = field(default_factory=_empty)
    """IPOPT's variable upper-bound multipliers."""
    partner: str = ""
    """A step of a two-step gait (lateral speed, :mod:`optimize.pair`): the file stem of the
    other step, the right step of the mirrored gait (``-vy``), whose mirror image is this
    gait's left step; empty for a one-step gait (and left out of its file). Of a pair, both
    records carry the pair's cost per step in ``cost`` and their own in ``step_cost``; the
    decision vector and multipliers (the pair's) are kept with step A, the ``+vy`` one."""
    step_cost: dict[str, float] = field(default_factory=dict)
    """A pair's step: this step's own cost by term (N^2 m^2 s); empty for a one-step gait."""

    @staticmethod
    def trajectory_fields() -> tuple[str, ...]:
        """The decision-variable groups the record stores (knot and midpoint arrays and the
        post-impact vectors), in field order; with ``times_s`` they are :data:`ARRAY_FIELDS`."""
        return _TRAJECTORY_FIELDS

    @property
    def multipliers(self) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """``(mult_g, mult_x_L, mult_x_U)`` for :func:`optimize.nlp.solve_ipopt`, or None
        when the gait has none (SNOPT, older files)."""
        if len(self.decision) == 0 or len(self.mult_x_L) != len(self.decision):
            return None
        return self.mult_g, self.mult_x_L, self.mult_x_U

    @property
    def speed_mps(self) -> float:
        return self.problem.speed_mps

    def summary(self) -> dict:
        """Key figures of the solve and its validation (the CLIs' JSON); of a pair's step,
        also its lateral speed, partner, own cost and the checks over both steps."""
        pair = {}
        if self.partner:
            pair = {"lateral_speed_mps": self.problem.lateral_speed_mps, "partner": self.partner,
                    "step_cost": self.step_cost, "pair": self.validation.get("pair")}  # fmt: skip
        return {
            "speed_mps": self.speed_mps,
            "status": self.status,
            "solver": self.solver,
            "solver_status": self.solver_status,
            "cost": self.cost,
            "iterations": self.iterations,
            "solve_time_s": self.solve_time_s,
            "dynamics_time_s": self.dynamics_time_s,
            "max_violation": self.validation["max_violation"],
            "worst_violation": self.validation["worst_violation"],
            "forward_sim_deviation_m": self.validation["forward_sim_deviation_m"],
            "periodicity_residual": self.validation["periodicity_residual"],
            "dynamics_residual_N": self.validation.get("dynamics_residual_N"),
            "problem_key": self.problem.key(),
            **pair,
        }

    def metadata(self) -> dict:
        """Everything but the arrays, as plain YAML-able data."""
        data = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)
                if f.name not in (*ARRAY_FIELDS, *SOLVER_ARRAY_FIELDS)}  # fmt: skip
        if not self.partner:  # a one-step gait's file is as it was before pairs
            data.pop("partner")
            data.pop("step_cost")
        data["problem"] = dataclasses.asdict(self.problem)
        data["problem_key"] = self.problem.key()
        return _plain(data)

    def save(self, stem: Path) -> tuple[Path, Path]:
        """Write ``stem.npz`` then ``stem.yaml``; return both paths."""
        stem = Path(stem)
        buffer = io.BytesIO()
        names = (*ARRAY_FIELDS, *SOLVER_ARRAY_FIELDS)
        np.savez(buffer, **{name: np.asarray(getattr(self, name)) for name in names})
        npz = atomic_write_bytes(stem.with_suffix(".npz"), buffer.getvalue())
        meta = atomic_write_text(
            stem.with_suffix(".yaml"), yaml.safe_dump(self.metadata(), sort_keys=False)
        )
        return meta, npz

    @classmethod
    def load(cls, stem: Path) -> Gait:
        """Read a gait saved by :meth:`save` (``stem`` with or without a suffix).

        Raises:
            OSError, ValueError: missing, unreadable or malformed files.
        """
        stem = Path(stem).with_suffix("")
        meta = yaml.safe_load(stem.with_suffix(".yaml").read_text())
        if not isinstance(meta, dict) or "problem" not in meta:
            raise ValueError(f"{stem.with_suffix('.yaml')} is not a gait file")
        stored = meta.pop("problem")
        if isinstance(stored, dict):  # files from before the choice are Hermite-Simpson's
            stored.setdefault("collocation", HERMITE_SIMPSON)
        problem = yaml_load_typed(schema=GaitProblem, data=yaml.safe_dump(stored))
        meta.pop("problem_key", None)
        with np.load(stem.with_suffix(".npz"), allow_pickle=False) as arrays:
            data = {name: arrays[name] for name in ARRAY_FIELDS if name != "uc"}
            if "uc" in arrays:  # files from before Lobatto collocation have none
                data["uc"] = arrays["uc"]
            data |= {name: arrays[name] for name in SOLVER_ARRAY_FIELDS if name in arrays}
        return cls(problem=problem, **meta, **data)


STEM_TAGS = {"lateral_speed_mps": "vy", "step_height_m": "h"}
"""File-stem tag of each grid axis besides speed (:data:`optimize.config.GRID_AXES`)."""


def gait_file_stem(speed_mps: float, **axes: float) -> str:
    """File stem of a gait by its grid point: the speed, then every other axis that is not 0
    by its :data:`STEM_TAGS` tag, each to 0.01 of its unit.

    >>> gait_file_stem(0.5), gait_file_stem(-1.0), gait_file_stem(0.3, step_height_m=-0.1)
    ('gait_p0_50', 'gait_m1_00', 'gait_p0_30_h_m0_10')
    """
    parts = [_signed(speed_mps)]
    for name, tag in STEM_TAGS.items():
        value = axes.pop(name, 0.0)
        if round(value, 2) != 0.0:
            parts.append(f"{tag}_{_signed(value)}")
    if axes:
        raise KeyError(f"no grid axis {next(iter(axes))!r}")
    return "gait_" + "_".join(parts)


def stair_pattern_stem(run_m: float, rise_m: float, split_m: float, step: str) -> str:
    """File stem of step ``step`` (``a`` or ``b``) of a stair pattern
    (:func:`optimize.pair.stair_pattern_steps`), each length to 0.001 m.

    >>> stair_pattern_stem(0.3, -0.1, 0.03, "a")
    'stairs_run_0_300_rise_m0_100_split_0_030_a'
    """
    def mm(value: float, sign: bool = False) -> str:
        return _signed(value, 3) if sign else _signed(value, 3)[1:]

    return f"stairs_run_{mm(run_m)}_rise_{mm(rise_m, True)}_split_{mm(split_m)}_{step}"


def _signed(value: float, decimals: int = 2) -> str:
    return f"{value:+.{decimals}f}".replace("+", "p").replace("-", "m").replace(".", "_")


def _plain(value):
    """Convert NumPy scalars and arrays inside ``value`` to Python floats and lists."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value


_TRAJECTORY_FIELDS = tuple(
    f.name
    for f in fields(Gait)
    if f.type in ("np.ndarray", np.ndarray) and f.name not in ("times_s", *SOLVER_ARRAY_FIELDS)
)
ARRAY_FIELDS = ("times_s", *_TRAJECTORY_FIELDS)
"""The arrays every gait file holds: the knot times and the trajectory fields."""
