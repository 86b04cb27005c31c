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


@pytest.mark.slow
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
        ("steps: [unclosed", "not valid YAML"),
        (
            "steps: {sx_m: [0.3], sy_m: [0.2]}\nswing: {apex_m: 0.1}",
            "swing has unknown keys ['apex_m']",
        ),
        (
            "steps: {sx_m: [0.3], sy_m: [0.2]}\nswing: {clearance_m: high}",
            "swing.clearance_m must be a number, got 'high'",
        ),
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


@pytest.mark.slow
def test_stairs_playback_reports_the_limits_it_breaks(tmp_path):
    result = _run("--scenario", "stairs", "--out", str(tmp_path), "--json")
    assert result.returncode == 4, result.stderr
    errors = [line for line in result.stderr.splitlines() if line.startswith("error")]
    assert len(errors) == 1 and "breaks its limits" in errors[0]
    summary = json.loads(result.stdout)
    assert summary["status"] == "limits_exceeded"
    worst = {v["kind"]: v for v in summary["violations"]}
    assert set(worst) == {"torque_limit_exceeded", "pulling_contact"}
    assert worst["torque_limit_exceeded"]["value"] == pytest.approx(1.397, abs=0.01)
    assert worst["torque_limit_exceeded"]["where"] == "toe_right"
    assert worst["pulling_contact"]["value"] == pytest.approx(-179.5, abs=2.0)
    assert summary["full_model"]["max_torque_ratio"] == pytest.approx(
        worst["torque_limit_exceeded"]["value"], abs=1e-4
    )
    report = json.loads((tmp_path / "stairs_plan.json").read_text())
    assert report["status"] == "limits_exceeded" and report["violations"] == summary["violations"]
    assert (tmp_path / "stairs_full_model.html").exists()  # the outputs are still written


def _main_exit(argv: list[str], capsys) -> tuple[int, list[str]]:
    """Exit code and stderr lines of ``planning.lip``'s ``main`` called in-process."""
    from planning.lip.__main__ import main

    try:
        code = main(argv)
    except SystemExit as exit_:
        code = exit_.code
    return code, [line for line in capsys.readouterr().err.splitlines() if line.strip()]


def test_non_utf8_scenario_exits_2_with_one_line(tmp_path, capsys):
    scenario = tmp_path / "latin1.yaml"
    scenario.write_bytes("name: caf\xe9\nsteps: {sx_m: [0.3], sy_m: [0.2]}\n".encode("latin-1"))
    code, lines = _main_exit(["--scenario", str(scenario), "--out", str(tmp_path / "o")], capsys)
    assert code == 2 and len(lines) == 1 and "not UTF-8" in lines[0]
    assert not (tmp_path / "o").exists()


def test_unwritable_out_is_refused_before_any_output(tmp_path, capsys, monkeypatch):
    import planning.lip.pipeline as pipeline

    monkeypatch.setattr(pipeline, "_plot", lambda run: pytest.fail("an output stage ran"))
    blocker = tmp_path / "file"
    blocker.write_text("")
    code, lines = _main_exit(["--scenario", "straight", "--out", str(blocker / "out")], capsys)
    assert code == 2 and len(lines) == 1 and "cannot write outputs" in lines[0]


def test_usage_error_is_one_line(capsys):
    code, lines = _main_exit(["--out", "x"], capsys)
    assert code == 2 and len(lines) == 1 and "--scenario" in lines[0]
