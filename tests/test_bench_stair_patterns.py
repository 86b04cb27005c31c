"""``python -m bench.stair_patterns``: bad input refused in one line before any solve."""

from __future__ import annotations

import pytest

from bench import stair_patterns
from tests.cli_runner import run_main


@pytest.mark.parametrize(
    ("argv", "message"),
    [(["--rises", "0.1,up"], "--rises '0.1,up'"),
     (["--rises", "0.3"], "pattern 0.3:0.3:0.03: lift-off height -0.3 m is outside"),
     (["--split", "0.2"], "the 0.174 m soles need 0.02 m from its edges"),
     (["--step-time", "0"], "step time 0.0 s must be positive")],
)  # fmt: skip
def test_bad_input_is_refused_in_one_line(argv, message, capsys, tmp_path) -> None:
    code, _, err = run_main(stair_patterns.main, [*argv, "--out", str(tmp_path)], capsys)
    assert code == 2 and len(err) == 1 and message in err[0], err
    assert not (tmp_path / "stair_patterns.json").exists()
