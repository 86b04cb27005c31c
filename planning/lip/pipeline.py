"""Stages of a 3D-LIP run: plan, plots, and (by default) the full-model kinematic playback,
its inverse dynamics and a meshcat replay; then the JSON report.

A playback whose inverse kinematics fails does not stop the run: the failure is recorded in
``LipRun.full_model_error``, the later full-model stages are skipped and the report says so.
A playback whose inverse dynamics breaks a physical limit (motor torque, pulling contact,
friction) is written out too, and its status says which limits it breaks.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from pydrake.multibody.plant import MultibodyPlant

from cassie_model.builder import make_plant
from common.cli import atomic_write_text
from planning.lip.dynamics import DynamicEvaluation, LimitViolation, evaluate_dynamics
from planning.lip.pattern import generate_plan
from planning.lip.plan import LipPlan
from planning.lip.playback import Playback, PlaybackError, play_back
from planning.lip.plots import write_animation, write_footprint_plot
from planning.lip.replay import full_model_replay_html
from planning.lip.report import (
    dynamics_report,
    plan_report,
    playback_report,
    violations_report,
)
from planning.lip.scenario import Scenario

PLAN_STAGE = "plan"
"""Name of the first stage, which only computes (it writes no file)."""
IK_FAILED = "ik_failed"
LIMITS_EXCEEDED = "limits_exceeded"


@dataclass
class LipRun:
    """State handed from stage to stage.

    Attributes:
        scenario: The request.
        out_dir: Directory for output files.
        plan: Set by the ``plan`` stage.
        outputs: Files written so far, by kind (``png``, ``gif``, ``html``, ``json``).
        playback: Set by the ``playback`` stage when inverse kinematics succeeds.
        full_model_error: Set by the ``playback`` stage when it fails (one line).
        dynamics: Set by the ``dynamics`` stage.
    """

    scenario: Scenario
    out_dir: Path
    plan: LipPlan | None = None
    outputs: dict[str, Path] = field(default_factory=dict)
    playback: Playback | None = None
    full_model_error: str | None = None
    dynamics: DynamicEvaluation | None = None
    _plant: MultibodyPlant | None = None

    def require_plan(self) -> LipPlan:
        """Return the plan; raise ``RuntimeError`` if the ``plan`` stage has not run."""
        if self.plan is None:
            raise RuntimeError("the plan stage must run before this stage")
        return self.plan

    def fixed_plant(self) -> MultibodyPlant:
        """Return the fixed-spring Cassie plant of the full-model stages (made once)."""
        if self._plant is None:
            self._plant = make_plant(variant="fixed")
        return self._plant

    @property
    def violations(self) -> tuple[LimitViolation, ...]:
        """The physical limits the full-model playback breaks (none without dynamics)."""
        return () if self.dynamics is None else self.dynamics.limit_violations()

    @property
    def status(self) -> str:
        """``"ok"``; ``"ik_failed"`` when the full-model playback found no pose; or
        ``"limits_exceeded"`` when its inverse dynamics breaks a limit (:attr:`violations`)."""
        if self.full_model_error is not None:
            return IK_FAILED
        return LIMITS_EXCEEDED if self.violations else "ok"

    def output_path(self, suffix: str) -> Path:
        """Return ``out_dir / <scenario name>_<suffix>``."""
        return self.out_dir / f"{self.scenario.name}_{suffix}"


@dataclass(frozen=True)
class Stage:
    """A named step of the pipeline.

    Attributes:
        name: Shown in the progress bar.
        run: Reads and updates the :class:`LipRun`.
    """

    name: str
    run: Callable[[LipRun], None]


def _plan(run: LipRun) -> None:
    run.plan = generate_plan(run.scenario)


def _plot(run: LipRun) -> None:
    run.outputs["png"] = write_footprint_plot(run.require_plan(), run.output_path("xy.png"))


def _animate(run: LipRun) -> None:
    run.outputs["gif"] = write_animation(run.require_plan(), run.output_path("lip.gif"))


def _playback(run: LipRun) -> None:
    try:
        run.playback = play_back(run.require_plan(), plant=run.fixed_plant())
    except PlaybackError as error:
        run.full_model_error = str(error)


def _dynamics(run: LipRun) -> None:
    if run.playback is not None:
        run.dynamics = evaluate_dynamics(run.require_plan(), run.playback, plant=run.fixed_plant())


def _replay(run: LipRun) -> None:
    if run.playback is not None:
        html = full_model_replay_html(run.require_plan(), run.playback)
        run.outputs["html"] = atomic_write_text(run.output_path("full_model.html"), html)


def _json(run: LipRun) -> None:
    report = {
        "status": run.status,
        "violations": violations_report(run.violations),
        **plan_report(run.require_plan()),
    }
    if run.full_model_error is not None:
        report["playback"] = {"status": "failed", "error": run.full_model_error}
    if run.playback is not None:
        report["playback"] = playback_report(run.playback)
    if run.dynamics is not None:
        report["dynamics"] = dynamics_report(run.dynamics)
    text = json.dumps(report, indent=1, allow_nan=False)
    run.outputs["json"] = atomic_write_text(run.output_path("plan.json"), text + os.linesep)


def lip_stages(*, write_json: bool, full_model: bool = True) -> list[Stage]:
    """Return the stages of a LIP run.

    Args:
        write_json: Add the JSON report stage (last).
        full_model: Add the full-model stages: kinematic playback (IK), inverse dynamics and
            the meshcat replay.
    """
    stages = [Stage(PLAN_STAGE, _plan), Stage("plot", _plot), Stage("animate", _animate)]
    if full_model:
        stages += [
            Stage("playback", _playback),
            Stage("dynamics", _dynamics),
            Stage("replay", _replay),
        ]
    if write_json:
        stages.append(Stage("json", _json))
    return stages
