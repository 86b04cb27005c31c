"""Virtual-constraint fit of one gait: Bezier curves of h0 over phase, and feedforward profiles.

The step's phase is ``tau = t / step_time_s`` in [0, 1]. The outputs h0 of
:mod:`cassie_model.outputs` (9, rad or m, for the gait's stance leg) are sampled on a uniform
phase grid of the interpolated solution (:class:`optimize.validate.DenseTrajectory`, as the
collocation defines it) and fitted by least squares with one Bezier polynomial per output.
The feedforward profiles are the solution's own values: motor torques ``u`` (N m, 10
motors in the plant's actuator order) and stance constraint forces ``lam`` (N, 7: front toe
point xyz, rear toe point yz, the two achilles rods), at the knot phases (Hermite-Simpson,
whose torques are first-order holds between knots) or at the knots and the interior nodes
(Lobatto, whose torques are free at the nodes); between them, first-order holds.

A :class:`GaitFit` is stored as one NumPy file (``allow_pickle=False``), written atomically.
"""

from __future__ import annotations

import io
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from cassie_model.kinematics import CassieKinematics
from cassie_model.outputs import OUTPUT_NAMES, virtual_outputs
from common.cli import atomic_write_bytes
from gaitlib.core import bezier
from optimize.config import full_grid_point
from optimize.dircon import StepModel
from optimize.gait import Gait
from optimize.validate import DenseTrajectory

OUTPUT_UNITS = ("rad", "rad", "rad", "m", "rad", "rad", "rad", "m", "rad")
"""Units of the outputs h0, in :data:`cassie_model.outputs.OUTPUT_NAMES` order."""
FIT_FORMAT_VERSION = 1
COST_NAMES = ("total", "torque", "posture")


@dataclass(frozen=True)
class FitConfig:
    """How the outputs are fitted."""

    degree: int = bezier.DEFAULT_DEGREE
    """Bezier degree of every output."""
    num_samples: int = 101
    """Uniform phase samples of h0 on [0, 1] (both ends included)."""

    def validate(self) -> FitConfig:
        """Check the fields; return ``self``.

        Raises:
            ValueError: a degree below 1 or fewer samples than coefficients.
        """
        if self.degree < 1:
            raise ValueError(f"Bezier degree {self.degree} must be >= 1")
        if self.num_samples < self.degree + 1:
            raise ValueError(f"{self.num_samples} samples cannot fit degree {self.degree}")
        return self


@dataclass
class GaitFit:
    """One gait as the library uses it: output curves, feedforward and key figures.

    Phases are dimensionless (``t / step_time_s``); forces and torques as in the module
    docstring.
    """

    speed_mps: float
    problem_key: str
    stance: str
    step_time_s: float
    step_length_m: float
    """Pelvis advance over the step (m, world x); the footstep length of a periodic gait."""
    cost: dict[str, float]
    """``total``, ``torque`` and ``posture`` (N^2 m^2 s), the gait's optimized cost."""
    coefficients: np.ndarray
    """Bezier coefficients of h0, ``(degree + 1, 9)`` (rad or m, see :data:`OUTPUT_UNITS`)."""
    fit_error: np.ndarray
    """Largest deviation of each fitted curve from the sampled h0 (9, rad or m)."""
    num_samples: int
    """Uniform phase samples of h0 that were fitted (and on which ``fit_error`` is taken)."""
    phase: np.ndarray
    """Phases of the feedforward profiles, ``(n,)``, from 0 to 1: the knots' (and, of a
    Lobatto gait, the interior nodes')."""
    u_ff: np.ndarray
    """Motor torques at those phases, ``(n, 10)`` (N m)."""
    lam_ff: np.ndarray
    """Stance constraint forces at those phases, ``(n, 7)`` (N)."""
    grid: dict[str, float] = field(default_factory=dict)
    """The gait's value on every grid axis by name (``GaitProblem.grid_point()``); an axis
    missing here (files written before the axes existed) is at its default."""

    @property
    def point(self) -> dict[str, float]:
        """The value on every :data:`optimize.config.GRID_AXES` axis, defaults filled in."""
        return full_grid_point(self.speed_mps, self.grid)

    @property
    def degree(self) -> int:
        return self.coefficients.shape[0] - 1

    @property
    def config(self) -> FitConfig:
        """The configuration this fit was made with."""
        return FitConfig(degree=self.degree, num_samples=self.num_samples)

    def to_bytes(self) -> bytes:
        """The fit as the bytes of an ``.npz`` file (no pickled objects)."""
        buffer = io.BytesIO()
        np.savez(
            buffer,
            format_version=np.array(FIT_FORMAT_VERSION),
            speed_mps=np.array(self.speed_mps),
            problem_key=np.array(self.problem_key),
            stance=np.array(self.stance),
            step_time_s=np.array(self.step_time_s),
            step_length_m=np.array(self.step_length_m),
            cost=np.array([self.cost[name] for name in COST_NAMES]),
            coefficients=self.coefficients,
            fit_error=self.fit_error,
            num_samples=np.array(self.num_samples),
            phase=self.phase,
            u_ff=self.u_ff,
            lam_ff=self.lam_ff,
            grid_axes=np.array(list(self.grid), dtype=str),
            grid_values=np.array(list(self.grid.values()), dtype=float),
        )
        return buffer.getvalue()

    def save(self, path: Path) -> Path:
        """Write the fit to ``path`` atomically; return ``path``."""
        return atomic_write_bytes(path, self.to_bytes())

    @classmethod
    def load(cls, path: Path) -> GaitFit:
        """Read a fit written by :meth:`save`.

        Raises:
            OSError, ValueError, KeyError: missing, unreadable or malformed file.
        """
        with np.load(Path(path), allow_pickle=False) as data:
            version = int(data["format_version"])
            if version != FIT_FORMAT_VERSION:
                raise ValueError(f"{path}: fit format {version}, expected {FIT_FORMAT_VERSION}")
            return cls(
                speed_mps=float(data["speed_mps"]),
                problem_key=str(data["problem_key"]),
                stance=str(data["stance"]),
                step_time_s=float(data["step_time_s"]),
                step_length_m=float(data["step_length_m"]),
                cost=dict(zip(COST_NAMES, map(float, data["cost"]), strict=True)),
                coefficients=data["coefficients"],
                fit_error=data["fit_error"],
                num_samples=int(data["num_samples"]),
                phase=data["phase"],
                u_ff=data["u_ff"],
                lam_ff=data["lam_ff"],
                grid=_grid(data),
            )


def _grid(data) -> dict[str, float]:
    if "grid_axes" not in data:
        return {}
    names, values = data["grid_axes"].tolist(), data["grid_values"].tolist()
    return dict(zip(names, map(float, values), strict=True))


def sample_outputs(gait: Gait, phase: np.ndarray, model: StepModel | None = None) -> np.ndarray:
    """h0 of the interpolated gait at the given phases, ``(len(phase), 9)`` (rad or m).

    Args:
        gait: the step.
        phase: phases in [0, 1].
        model: the gait's :class:`~optimize.dircon.StepModel` (made if not given).
    """
    model = model or StepModel(gait.problem.stance)
    trajectory = DenseTrajectory(gait, model)
    kinematics = CassieKinematics(model.plant)
    context = model.plant.CreateDefaultContext()
    step_time_s = gait.problem.step_time_s
    return np.array([
        virtual_outputs(kinematics, model.coords, context, trajectory.q(tau * step_time_s),
                        gait.problem.stance)
        for tau in phase
    ])  # fmt: skip


def fit_gait(gait: Gait, config: FitConfig | None = None) -> GaitFit:
    """Fit the virtual constraints of ``gait`` and collect its feedforward (module docstring)."""
    config = (config or FitConfig()).validate()
    samples = np.linspace(0.0, 1.0, config.num_samples)
    model = StepModel(gait.problem.stance)
    h = sample_outputs(gait, samples, model)
    coefficients = bezier.fit(samples, h, config.degree)
    x = model.coords.q_index("pelvis_x")
    trajectory = DenseTrajectory(gait, model)
    times = np.asarray(gait.times_s, dtype=float)
    if trajectory.lobatto:
        times = np.sort(np.concatenate([times, trajectory.node_times()]))
    return GaitFit(
        speed_mps=float(gait.speed_mps),
        problem_key=gait.problem.key(),
        stance=gait.problem.stance,
        step_time_s=float(gait.problem.step_time_s),
        step_length_m=float(gait.q[-1, x] - gait.q[0, x]),
        cost={name: float(gait.cost[name]) for name in COST_NAMES},
        coefficients=coefficients,
        fit_error=bezier.fit_error(coefficients, samples, h),
        num_samples=config.num_samples,
        phase=times / gait.problem.step_time_s,
        u_ff=np.array([trajectory.torques(t) for t in times]),
        lam_ff=np.array([trajectory.forces(t) for t in times]),
        grid=gait.problem.grid_point(),
    )


def describe_outputs() -> list[str]:
    """Output names with their units, e.g. ``"torso_roll (rad)"``, in h0 order."""
    return [f"{name} ({unit})" for name, unit in zip(OUTPUT_NAMES, OUTPUT_UNITS, strict=True)]
