"""Stages of a 3D-LIP run: plan, then outputs. Later stages (e.g. full-model inverse
kinematics and inverse dynamics) consume ``LipRun.plan`` and are appended to the list.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from planning.atomic_io import atomic_write_text
from planning.lip.pattern import generate_plan
from planning.lip.plan import LipPlan
from planning.lip.plots import write_animation, write_footprint_plot
from planning.lip.report import plan_report
from planning.lip.scenario import Scenario


@dataclass
class LipRun:
    """State handed from stage to stage.

    Attributes:
        scenario: The request.
        out_dir: Directory for output files.
        plan: Set by the ``plan`` stage.
        outputs: Files written so far, by kind (``png``, ``gif``, ``json``).
    """

    scenario: Scenario
    out_dir: Path
    plan: LipPlan | None = None
    outputs: dict[str, Path] = field(default_factory=dict)

    def require_plan(self) -> LipPlan:
        """Return the plan; raise ``RuntimeError`` if the ``plan`` stage has not run."""
        if self.plan is None:
            raise RuntimeError("the plan stage must run before this stage")
        return self.plan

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


def _json(run: LipRun) -> None:
    text = json.dumps(plan_report(run.require_plan()), indent=1, allow_nan=False)
    run.outputs["json"] = atomic_write_text(run.output_path("plan.json"), text + os.linesep)


def lip_stages(*, write_json: bool) -> list[Stage]:
    """Return the stages of a LIP run: plan, xy plot, 3D animation and optionally JSON."""
    stages = [Stage("plan", _plan), Stage("plot", _plot), Stage("animate", _animate)]
    if write_json:
        stages.append(Stage("json", _json))
    return stages
