"""Scenario dataclasses and the YAML loader: shipped files and every kind of bad value."""

from __future__ import annotations

import math
import textwrap

import pytest

from planning.errors import PlanningInputError
from planning.lip.feasibility import InfeasiblePlanError, horizontal_reach_m
from planning.lip.footsteps import StepRow
from planning.lip.pattern import generate_plan
from planning.lip.scenario import (
    SHIPPED_SCENARIOS,
    PendulumConfig,
    Scenario,
    load_scenario,
    resolve_scenario_path,
    scenario_from_dict,
)

MINIMAL = """
steps:
  sx_m: [0.0, 0.3, 0.0]
  sy_m: [0.2, 0.2, 0.2]
"""


def _write(tmp_path, text: str):
    path = tmp_path / "case.yaml"
    path.write_text(textwrap.dedent(text))
    return path


def test_shipped_scenarios_load_with_cassie_defaults():
    for name in SHIPPED_SCENARIOS:
        scenario = load_scenario(path=resolve_scenario_path(spec=name))
        assert scenario.name == name
        assert scenario.pendulum.com_height_m == 0.85
        assert scenario.pendulum.support_time_s == 0.4
        assert scenario.initial.first_support == "right"
    straight = load_scenario(path=resolve_scenario_path(spec="straight"))
    assert [row.sx_m for row in straight.steps] == [0.0, 0.3, 0.3, 0.3, 0.0]
    assert [row.sy_m for row in straight.steps] == [0.2] * 5


def test_minimal_file_takes_defaults_and_file_name(tmp_path):
    scenario = load_scenario(path=_write(tmp_path, MINIMAL))
    assert scenario.name == "case"
    assert scenario.pendulum == PendulumConfig()
    assert scenario.steps[1] == StepRow(0.3, 0.2, 0.0, 0.0)
    assert scenario.initial.com_start == "walk_primitive"


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (MINIMAL + "pendulum: {support_time_s: -0.4}", r"pendulum.support_time_s must be > 0"),
        (MINIMAL + "pendulum: {com_height_m: 0.0}", r"pendulum.com_height_m must be > 0"),
        (MINIMAL + "pendulum: {com_height_m: 1.2}", r"below limits.max_leg_length_m"),
        (MINIMAL + "pendulum: {com_height_m: .nan}", r"com_height_m must be a finite number"),
        (MINIMAL + "pendulum: {com_height_m: true}", r"com_height_m must be a number, got True"),
        (MINIMAL + "pendulum: {zc: 0.8}", r"pendulum has unknown keys \['zc'\]"),
        (MINIMAL + "extra: 1", r"unknown keys \['extra'\]"),
        (MINIMAL + "swing: {clearance_m: -0.1}", r"swing.clearance_m must be >= 0"),
        (MINIMAL + "foot_placement: {weight_velocity: 0}", r"weight_velocity must be > 0"),
        (MINIMAL + "output: {animation_fps: 2.5}", r"animation_fps must be an integer"),
        (MINIMAL + "output: {animation_fps: 500}", r"animation_fps must be an integer 1..50"),
        (MINIMAL + "output: {sample_period_s: 0}", r"sample_period_s must be >= 0.001"),
        (MINIMAL + "name: ../escape", r"name must be letters"),
        (MINIMAL + "initial: {first_support: middle}", r"first_support must be 'left' or"),
        (MINIMAL + "initial: {com_xy_m: [0, 0]}", r"needs initial.com_start: given"),
        (MINIMAL + "initial: {com_start: given}", r"initial.com_xy_m must be a pair"),
        (MINIMAL + "initial: {support_foot_xy_m: [0, 0, 0]}", r"must be a pair"),
        ("steps: {sx_m: [0.0, 0.3], sy_m: [0.2]}", r"steps.sy_m has 1 entries"),
        ("steps: {sx_m: [0.0, 'x'], sy_m: [0.2, 0.2]}", r"steps.sx_m must be a number, got 'x'"),
        ("steps: {sx_m: [0.0]}", r"steps is missing keys \['sy_m'\]"),
        ("steps: {sx_m: [0.3], sy_m: [-0.2]}", r"steps\[n=1\].sy_m must be >= 0"),
        ("steps: {sx_m: [0.3], sy_m: [0.2], sz: [1]}", r"steps has unknown keys \['sz'\]"),
        ("steps: {sx_m: [], sy_m: []}", r"non-empty list"),
        ("name: x", r"missing keys \['steps'\]"),
        ("- 1\n- 2", r"the document must be a mapping"),
        (MINIMAL + "output: {animation_fps: fast}", r"output.animation_fps must be an integer"),
        (
            MINIMAL + "initial: {heading_deg: [0]}",
            r"initial.heading_deg must be a number, got \[0\]",
        ),
        (MINIMAL + "pendulum: []", r"pendulum must be a mapping"),
        ("steps: [unclosed", r"not valid YAML at line 1"),
    ],
)
def test_bad_values_are_named(tmp_path, text, message):
    path = _write(tmp_path, text)
    with pytest.raises(PlanningInputError, match=message) as caught:
        load_scenario(path=path)
    assert str(caught.value).startswith(f"{path}: ")
    assert "\n" not in str(caught.value)


def test_unknown_key_and_wrong_type_are_named(tmp_path):
    with pytest.raises(PlanningInputError, match=r"swing has unknown keys \['height_m'\]"):
        load_scenario(path=_write(tmp_path, MINIMAL + "swing: {height_m: 0.1}"))
    with pytest.raises(
        PlanningInputError, match=r"limits.max_leg_length_m must be a number, got 'long'"
    ):
        load_scenario(path=_write(tmp_path, MINIMAL + "limits: {max_leg_length_m: long}"))


def test_non_utf8_file_is_refused(tmp_path):
    path = tmp_path / "latin.yaml"
    path.write_bytes(MINIMAL.encode() + "description: caf\xe9\n".encode("latin-1"))
    with pytest.raises(PlanningInputError, match=r"not UTF-8 text \(utf-8 .* byte \d+"):
        load_scenario(path=path)


def test_dict_scenario_is_read_like_a_file():
    scenario = scenario_from_dict({"steps": {"sx_m": (0.0, 0.3), "sy_m": [0.2, 0.2]}},
                                  default_name="d")  # fmt: skip
    assert scenario.name == "d" and scenario.steps[1] == StepRow(0.3, 0.2, 0.0, 0.0)
    with pytest.raises(PlanningInputError, match=r"scenario: unknown keys \['stepz'\]"):
        scenario_from_dict({"stepz": {}}, default_name="d")


def test_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(PlanningInputError, match="cannot read"):
        load_scenario(path=tmp_path / "absent.yaml")


def test_programmatic_scenario_is_validated_too():
    with pytest.raises(PlanningInputError, match=r"steps\[n=1\].sx_m"):
        Scenario(name="x", steps=(StepRow(math.inf, 0.2, 0.0, 0.0),))
    with pytest.raises(PlanningInputError, match="at least one row"):
        Scenario(name="x", steps=())


def test_step_beyond_leg_reach_is_rejected_with_the_row(tmp_path):
    reach = horizontal_reach_m(max_leg_length_m=1.0, drop_m=0.85)
    assert reach == pytest.approx(math.sqrt(1 - 0.85**2), abs=1e-12)
    ok_sx = 2 * math.sqrt(reach**2 - 0.1**2) - 1e-6  # half step just inside the reach
    fine = load_scenario(path=_write(tmp_path, f"steps: {{sx_m: [{ok_sx}], sy_m: [0.2]}}"))
    generate_plan(fine)
    too_long = load_scenario(path=_write(tmp_path, MINIMAL.replace("0.3,", "1.2,")))
    with pytest.raises(InfeasiblePlanError, match=r"row n=2: half step 0.608 m .*sx_m=1.2"):
        generate_plan(too_long)


def test_modified_placement_beyond_the_leg_is_rejected(tmp_path):
    # A fast start far off the primitive pushes p* beyond the reach of the leg.
    text = MINIMAL + "initial: {com_start: given, com_xy_m: [0, 0], com_velocity_xy_mps: [2.5, 0]}"
    with pytest.raises(InfeasiblePlanError, match=r"phase n=\d: the CoM gets .* m from stance"):
        generate_plan(load_scenario(path=_write(tmp_path, text)))
