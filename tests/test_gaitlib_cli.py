"""``python -m gaitlib.build`` and ``python -m gaitlib.report``: input checks, output, exit
codes. The build runs on the fake solver (the real one is too slow for the suite)."""

from __future__ import annotations

import json
import subprocess
import sys
from functools import partial

import pytest
from cli_runner import run_main
from gaitlib_synthetic import fake_solve

import gaitlib.build as build_cli
import gaitlib.report as report_cli
from gaitlib.core.builder import build_library
from optimize.config import HERMITE_SIMPSON as HS  # the references' transcription
from optimize.config import GaitProblem


@pytest.mark.parametrize(
    "args, message",
    [
        (["--speeds", "1:-1:0.1"], "the range decreases"),
        (["--speeds", "a:b"], "a range is start:stop:step"),
        (["--speeds", "0:1:0"], "the step must be positive"),
        (["--speeds", "-3:0:1"], "speed -3.0 m/s is outside [-2.0, 2.0] m/s"),
        (["--speeds", "0.5", "--knots", "3"], "3 knots: at least 5 are needed"),
        (["--speeds", "0.5", "--workers", "0"], "--workers 0: at least 1"),
        (["--speeds", "0.5", "--scheduler", "tcp://x:1"], "--scheduler needs --executor dask"),
        (
            ["--speeds", "0.5", "--executor", "dask", "--scheduler-timeout", "0"],
            "--scheduler-timeout 0: it must be positive",
        ),
        (["--speeds", "0.5", "--config", "/no/such.yaml"], "cannot read config"),
        (["--speeds", "0.5", "--executor", "mpi"], "invalid choice: 'mpi'"),
        (["--speeds", "0.5", "--degree", "0"], "Bezier degree 0 must be >= 1"),
    ],
)
def test_build_refuses_bad_input_in_one_line(tmp_path, capsys, args, message):
    code, _, err = run_main(build_cli.main, [*args, "--cache", str(tmp_path)], capsys)
    assert code == 2 and len(err) == 1 and message in err[0], err
    assert not (tmp_path / "manifest.yaml").exists()


def test_build_refuses_an_unwritable_cache(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    code, _, err = run_main(build_cli.main, ["--speeds", "0", "--cache", str(blocker)], capsys)
    assert code == 2 and len(err) == 1 and "cannot write to cache" in err[0]


def fake_build(fail=None):
    return partial(build_library, solve=partial(fake_solve, fail=fail))


def test_build_json_lists_every_gait(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(build_cli, "build_library", fake_build())
    args = ["--speeds", "-0.1:0.1:0.1", "--cache", str(tmp_path), "--executor", "inline",
            "--knots", "6", "--collocation", HS]  # fmt: skip
    code, out, _ = run_main(build_cli.main, [*args, "--json"], capsys)
    assert code == 0
    gaits = json.loads(out)["gaits"]
    assert [g["speed_mps"] for g in gaits] == [-0.1, 0.0, 0.1]
    assert all(g["status"] == "solved" and not g["reused"] for g in gaits)
    assert {"cost", "solve_time_s"} <= gaits[0].keys()
    code, out, _ = run_main(build_cli.main, args, capsys)
    assert code == 0 and "3 verified and reused" in out and out.count("verified, reused") == 3
    (tmp_path / "gait_p0_10.yaml").write_text("altered")
    code, out, err = run_main(build_cli.main, [*args, "--degree", "4"], capsys)
    assert code == 0 and "rebuilt (gait_p0_10.yaml is altered" in out
    assert out.count("verified, reused, refitted") == 2
    assert any("gait_p0_10.yaml is altered" in line for line in err)


def test_build_exits_1_when_a_gait_failed(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(build_cli, "build_library", fake_build({0.1: "always"}))
    args = [
        "--speeds",
        "0,0.1",
        "--cache",
        str(tmp_path),
        "--executor",
        "inline",
        "--knots",
        "6",
        "--collocation",
        HS,
    ]
    code, out, _ = run_main(build_cli.main, args, capsys)
    assert code == 1
    assert "failed" in out and "Infeasible (synthetic)" in out and "1 failed" in out


@pytest.fixture()
def cache(tmp_path):
    folder = tmp_path / "cache"
    template = GaitProblem(collocation=HS, num_knots=6)
    build_library([0.0, 0.2, 0.4], cache_dir=folder, problem_template=template,
                  executor="inline", solve=partial(fake_solve, fail={0.4: "always"}))  # fmt: skip
    return folder


@pytest.mark.slow
def test_report_writes_figures_replays_and_an_index(cache, tmp_path):
    out = tmp_path / "report"
    result = subprocess.run(
        [sys.executable, "-m", "gaitlib.report", "--cache", str(cache), "--out", str(out),
         "--replay", "0.2", "--steps", "2", "--json"],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    files = json.loads(result.stdout)
    assert len(files["figures"]) == 7 and files["speeds_mps"] == [0.0, 0.2]
    for path in files["figures"]:
        with open(path, "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    index = (out / "index.html").read_text()
    assert "replay_gait_p0_20.html" in index and "joint_trajectories.png" in index
    assert "failed" in index  # the failed gait is listed
    assert (out / "replay_gait_p0_20.html").stat().st_size > 10_000


@pytest.mark.parametrize(
    "args, message",
    [
        (["--replay", "0.3"], "no gait at 0.3 m/s; stored: 0, 0.2"),
        (["--replay", "x"], "--replay: speeds 'x'"),
        (["--steps", "0"], "--steps 0"),
    ],
)
def test_report_refuses_bad_input_in_one_line(cache, tmp_path, capsys, args, message):
    argv = ["--cache", str(cache), "--out", str(tmp_path / "r"), *args]
    code, _, err = run_main(report_cli.main, argv, capsys)
    assert code == 2 and len(err) == 1 and message in err[0], err


def test_report_refuses_a_damaged_or_missing_library(cache, tmp_path, capsys):
    (cache / "gait_p0_00_fit.npz").write_bytes(b"garbage")
    code, _, err = run_main(report_cli.main, ["--cache", str(cache), "--out", str(tmp_path)],
                            capsys)  # fmt: skip
    assert code == 2 and len(err) == 1 and "gait_p0_00_fit.npz is altered" in err[0]
    empty = tmp_path / "empty"
    empty.mkdir()
    code, _, err = run_main(report_cli.main, ["--cache", str(empty), "--out", str(tmp_path)],
                            capsys)  # fmt: skip
    assert code == 2 and "not a gait library" in err[0]


@pytest.mark.parametrize("module", ["gaitlib.build", "gaitlib.report"])
def test_help_runs_as_a_module(module):
    result = subprocess.run([sys.executable, "-m", module, "--help"], capture_output=True,
                            text=True, timeout=120)  # fmt: skip
    assert result.returncode == 0 and "--json" in result.stdout
