"""``python -m bench.library_costs``: costs compared grid point by grid point."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from bench import library_costs
from tests.cli_runner import run_main


def _library(folder: Path, costs: dict[tuple[float, float, float], float], *,
             grid: bool = True) -> Path:  # fmt: skip
    """A library manifest of solved entries with these costs; ``grid=False`` writes format-1
    entries (speed only, no ``grid`` block)."""
    entries = []
    for (vx, vy, h), cost in costs.items():
        entry = {"speed_mps": vx, "problem_key": "0", "stem": f"gait_{vx}_{vy}_{h}",
                 "status": "solved", "solver_status": "done (IPOPT status 0, exact Hessian)",
                 "initial_guess": "cold", "cost": {"total": cost}, "solve_time_s": 1.0,
                 "iterations": 1}  # fmt: skip
        if grid:
            entry["grid"] = {"speed_mps": vx, "lateral_speed_mps": vy, "step_height_m": h}
        entries.append(entry)
    folder.mkdir()
    manifest = {"format_version": 2 if grid else 1, "entries": entries}
    (folder / "manifest.yaml").write_text(yaml.safe_dump(manifest))
    return folder


def test_changes_per_point_and_the_limit(tmp_path, capsys) -> None:
    reference = _library(tmp_path / "ref", {(0.0, 0.0, 0.0): 4000.0, (0.5, 0.0, 0.0): 4000.0},
                         grid=False)  # fmt: skip
    ours = _library(tmp_path / "ours", {(0.0, 0.0, 0.0): 3960.0, (0.5, 0.0, 0.0): 4030.0,
                                        (0.5, 0.1, 0.0): 9999.0})  # fmt: skip
    argv = ["--library", str(ours), "--reference", str(reference), "--out", str(tmp_path)]
    code, out, err = run_main(library_costs.main, [*argv, "--limit-percent", "1"], capsys)
    assert code == 0 and not err
    assert "| +0.00 | +0.00 | +0.00 | 3960.0 | 4000.0 | -1.00 % |" in out
    assert "largest change: +0.75 % at +0.50 m/s (2 grid points)" in out
    data = json.loads((tmp_path / "library_costs.json").read_text())
    assert [row["change_percent"] for row in data["rows"]] == pytest.approx([-1.0, 0.75])
    code, _, _ = run_main(library_costs.main, [*argv, "--limit-percent", "0.5"], capsys)
    assert code == 1


def test_bad_references_are_refused_in_one_line(tmp_path, capsys) -> None:
    ours = _library(tmp_path / "ours", {(0.0, 0.0, 0.0): 1.0})
    for reference, message in [(str(tmp_path / "none"), "neither a library folder"),
                               ("no-such-revision:library_cache", "no-such-revision")]:  # fmt: skip
        argv = ["--library", str(ours), "--reference", reference]
        code, _, err = run_main(library_costs.main, argv, capsys)
        assert code == 2 and len(err) == 1 and message in err[0], err
