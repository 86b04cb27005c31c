"""Speed specs and warm-start chains of a library build."""

from __future__ import annotations

import pytest

from gaitlib.core.build_plan import (
    Chain,
    SpeedSpecError,
    parse_speeds,
    split_jobs,
    warm_start_chains,
)
from optimize.gait import gait_file_stem


def test_inclusive_range_without_float_drift():
    speeds = parse_speeds("-1:1:0.1")
    assert len(speeds) == 21 and speeds[0] == -1.0 and speeds[-1] == 1.0
    assert 0.3 in speeds and -0.7 in speeds and 0.0 in speeds
    assert len({gait_file_stem(v) for v in speeds}) == 21
    assert parse_speeds("0:0.3:0.1") == [0.0, 0.1, 0.2, 0.3]
    assert parse_speeds("0.5:0.5:0.1") == [0.5]


def test_comma_list_is_sorted():
    assert parse_speeds(" 1.0, -0.5,0 ") == [-0.5, 0.0, 1.0]
    assert parse_speeds("-0") == [0.0] and gait_file_stem(parse_speeds("-0")[0]) == "gait_p0_00"


@pytest.mark.parametrize(
    "spec, message",
    [
        ("1:-1:0.1", "the range decreases"),
        ("a:b", "a range is start:stop:step"),
        ("a:1:0.1", "'a' is not a number"),
        ("0:1:0", "the step must be positive"),
        ("0:1:-0.1", "the step must be positive"),
        ("-3:0:0.5", "speed -3.0 m/s is outside [-2.0, 2.0] m/s"),
        ("0.5,2.5", "speed 2.5 m/s is outside"),
        ("0.5,0.5", "0.5 m/s is given twice"),
        ("0.101,0.104", "share the file name gait_p0_10"),
        ("", "no speeds given"),
        ("inf", "not a finite number"),
        ("0:1:1e-9", "more than"),
    ],
)
def test_bad_specs_raise_one_clear_error(spec, message):
    with pytest.raises(SpeedSpecError, match=message.replace("[", r"\[").replace("]", r"\]")):
        parse_speeds(spec)
    assert issubclass(SpeedSpecError, ValueError)


def test_chains_run_outward_from_the_speed_nearest_zero():
    plan = warm_start_chains(parse_speeds("-1:1:0.5"))
    assert plan.centre_mps == 0.0
    assert plan.chains == (Chain(0.0, (0.5, 1.0)), Chain(0.0, (-0.5, -1.0)))
    assert plan.speeds_mps == [-1.0, -0.5, 0.0, 0.5, 1.0]


def test_one_sided_ranges_have_one_chain():
    plan = warm_start_chains([0.4, 0.2, 0.3])
    assert plan.centre_mps == 0.2 and plan.chains == (Chain(0.2, (0.3, 0.4)),)
    assert warm_start_chains([0.7]).chains == ()


def test_jobs_share_the_chains_out():
    up, down = Chain(0.0, (0.1, 0.2, 0.3)), Chain(0.0, (-0.1, -0.2))
    assert split_jobs([up, down], 2) == [[up], [down]]
    assert split_jobs([up, down], 8) == [[up], [down]]
    assert split_jobs([down, up], 1) == [[up, down]]
    assert split_jobs([], 4) == []
    with pytest.raises(ValueError, match="at least 1"):
        split_jobs([up], 0)
