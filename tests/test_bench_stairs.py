"""``python -m bench.stairs``: the largest rise walked, and bad input refused."""

from __future__ import annotations

import pytest

from bench import stairs
from tests.cli_runner import run_main


def _run(rise_m: float, walked: bool, known: bool = False) -> dict:
    return {"rise_m": rise_m, "walked": walked, "known_terrain": known}


def test_largest_rise_walked_and_every_rise_below() -> None:
    runs = [_run(0.02, True), _run(0.03, True), _run(0.04, False), _run(0.05, True),
            _run(0.06, False), _run(0.02, False, known=True)]  # fmt: skip
    assert stairs.largest_walked(runs, known=False) == {"largest_m": 0.05,
                                                        "every_rise_up_to_m": 0.03}  # fmt: skip
    assert stairs.largest_walked(runs, known=True) == {"largest_m": 0.0,
                                                       "every_rise_up_to_m": 0.0}  # fmt: skip


@pytest.mark.parametrize(
    ("argv", "message"),
    [(["--rises", "0.1:0.05:0.01"], "--rises '0.1:0.05:0.01'"),
     (["--rises", "a:b"], "expected START:STOP:STEP"),
     (["--run", "0.05"], "--run 0.05"),
     (["--duration", "0"], "--duration 0"),
     (["--speed", "3"], "--speed 3.0")],
)  # fmt: skip
def test_bad_input_is_refused_in_one_line(argv, message, capsys) -> None:
    code, _, err = run_main(stairs.main, argv, capsys)
    assert code == 2 and len(err) == 1 and message in err[0], err
