"""The ``python -m planning.lip`` command: outputs of each shipped scenario, bad-input exits."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from PIL import Image

from planning.lip.scenario import SHIPPED_SCENARIOS

REPO = Path(__file__).resolve().parents[1]
COMMAND = [sys.executable, "-m", "planning.lip"]


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [*COMMAND, *args], cwd=REPO, capture_output=True, text=True, timeout=120, check=False
    )


@pytest.fixture(scope="module")
def shipped_runs(tmp_path_factory) -> dict[str, tuple[subprocess.CompletedProcess[str], Path]]:
    """Run the three shipped scenarios concurrently (each renders a GIF)."""
    out = tmp_path_factory.mktemp("lip_cli")
    started = {
        name: subprocess.Popen(
            [*COMMAND, "--scenario", name, "--out", str(out), "--json", "--no-full-model"],
            cwd=REPO,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for name in SHIPPED_SCENARIOS
    }
    runs = {}
    for name, process in started.items():
        stdout, stderr = process.communicate(timeout=120)
        runs[name] = (
            subprocess.CompletedProcess(process.args, process.returncode, stdout, stderr),
            out,
        )
    return runs


@pytest.mark.parametrize("name", SHIPPED_SCENARIOS)
def test_shipped_scenario_writes_png_gif_json(shipped_runs, name):
    result, out = shipped_runs[name]
    assert result.returncode == 0, result.stderr
    summary = json.loads(result.stdout)
    png, gif, plan_json = (
        out / f"{name}_xy.png",
        out / f"{name}_lip.gif",
        out / f"{name}_plan.json",
    )
    assert summary["outputs"] == {"png": str(png), "gif": str(gif), "json": str(plan_json)}
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with Image.open(gif) as animation:
        assert animation.format == "GIF"
        assert animation.n_frames > 10
    report = json.loads(plan_json.read_text())
    steps = len(
        yaml.safe_load((REPO / "planning/lip/scenarios" / f"{name}.yaml").read_text())["steps"][
            "sx_m"
        ]
    )
    assert report["summary"]["steps"] == steps == summary["steps"]
    assert len(report["footsteps"]) == steps + 1
    assert len(report["boundaries"]) == steps + 1
    assert len(report["phases"]) == steps
    for footstep in report["footsteps"]:
        assert {"reference_xy_m", "modified_xy_m", "ground_height_m"} <= set(footstep)
    final = report["boundaries"][-1]["com_position_m"]
    assert final == pytest.approx(summary["final_com_position_m"], abs=1e-6)
    assert not list(out.glob(".*.tmp"))  # atomic writes leave no temporary files


def _bad_file(tmp_path: Path, text: str) -> str:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    return str(path)


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("pendulum: {support_time_s: -0.4}\nsteps: {sx_m: [0.3], sy_m: [0.2]}", "support_time_s"),
        ("pendulum: {com_height_m: 0}\nsteps: {sx_m: [0.3], sy_m: [0.2]}", "com_height_m"),
        ("steps: {sx_m: [0.0, 1.5, 0.0], sy_m: [0.2, 0.2, 0.2]}", "sx_m=1.5"),
        ("steps: {sx_m: [0.0, 0.3], sy_m: [0.2]}", "steps.sy_m"),
        ("steps: [unclosed", "invalid YAML"),
    ],
)
def test_bad_input_exits_2_with_one_line(tmp_path, text, fragment):
    result = _run("--scenario", _bad_file(tmp_path, text), "--out", str(tmp_path / "out"))
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ")
    assert fragment in lines[0]
    assert "Traceback" not in result.stderr
    assert not (tmp_path / "out").exists()


def test_missing_scenario_file_exits_2(tmp_path):
    result = _run("--scenario", str(tmp_path / "nope.yaml"), "--out", str(tmp_path))
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and "cannot read" in result.stderr


def test_help():
    result = _run("--help")
    assert result.returncode == 0
    assert "--scenario" in result.stdout and "--json" in result.stdout
