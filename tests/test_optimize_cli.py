"""``python -m optimize.solve``: bad input is refused before any solving."""

from __future__ import annotations

import subprocess
import sys

import pytest


@pytest.mark.parametrize(
    "args, message",
    [
        (["--speed", "2.5"], "speed 2.5 m/s is outside [-2.0, 2.0] m/s"),
        (["--speed", "0.5", "--knots", "3"], "3 knots: at least 5 are needed"),
        (
            ["--speed", "0.5", "--lateral-speed", "0.7"],
            "lateral speed 0.7 m/s is outside [-0.5, 0.5] m/s",
        ),
        (["--speed", "0.5", "--solver", "cplex"], "unknown solver 'cplex'"),
        (["--speed", "0.5", "--warm-start", "/no/such/gait"], "cannot read warm start"),
        (["--speed", "fast"], "invalid float value: 'fast'"),
        ([], "--speed is required (or --stair-pattern)"),
        (["--stair-pattern", "0.3:0.1"], "--stair-pattern '0.3:0.1': expected RUN:RISE:SPLIT"),
        (["--stair-pattern", "0.3:0.1:0.2"], "0.174 m soles need 0.02 m from its edges"),
        (["--stair-pattern", "0.3:0.25:0.03"], "0.3:0.25:0.03: lift-off height -0.25 m is outside"),
    ],
)
def test_bad_input_gives_one_line_and_exit_code_2(tmp_path, args, message):
    result = subprocess.run(
        [sys.executable, "-m", "optimize.solve", *args, "--out", str(tmp_path)],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    lines = [line for line in result.stderr.splitlines() if not line.startswith("INFO:drake")]
    assert result.returncode == 2
    assert len(lines) == 1 and message in lines[0], result.stderr
