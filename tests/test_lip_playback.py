"""Full-model kinematic playback of LIP plans: IK residuals, targets, replay, CLI outputs."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from browser import cassie_pixel_fraction, screenshot

from cassie_model.coordinates import CassieCoordinates
from cassie_model.kinematics import CassieKinematics
from planning.lip.pattern import generate_plan
from planning.lip.playback import PlaybackError, play_back
from planning.lip.replay import replay_frames
from planning.lip.scenario import load_scenario, resolve_scenario_path, scenario_from_dict

REPO = Path(__file__).resolve().parents[1]
SHORT_STRAIGHT = {
    "name": "short",
    "steps": {"sx_m": [0.0, 0.3, 0.0], "sy_m": [0.2, 0.2, 0.2]},
}
SHORT_TURN = {
    "name": "short_turn",
    "steps": {"sx_m": [0.0, 0.25, 0.25], "sy_m": [0.2] * 3, "s_theta_deg": [0.0, 15.0, 15.0]},
}
TOO_HIGH = {  # the LIP accepts it (leg limit 1.2 m), Cassie's legs cannot reach
    "name": "too_high",
    "pendulum": {"com_height_m": 0.97},
    "steps": {"sx_m": [0.0, 0.3, 0.0], "sy_m": [0.2, 0.2, 0.2]},
    "limits": {"max_leg_length_m": 1.2},
}


@pytest.fixture(scope="module")
def straight(fixed_plant):
    plan = generate_plan(load_scenario(path=resolve_scenario_path(spec="straight")))
    return plan, play_back(plan, plant=fixed_plant)


@pytest.fixture(scope="module")
def turn(fixed_plant):
    plan = generate_plan(scenario_from_dict(SHORT_TURN, default_name="short_turn"))
    return plan, play_back(plan, plant=fixed_plant)


def test_ik_residuals_over_the_straight_walk(fixed_plant, straight):
    plan, playback = straight
    assert playback.sample_rate_hz == pytest.approx(200.0)
    assert [len(phase.times_s) for phase in playback.phases] == [81] * len(plan.phases)
    residuals = playback.residuals
    assert residuals.foot_position_max_m <= 1e-3  # the bound; ~1e-9 m is reached
    assert residuals.rod_closure_max_m <= 1e-6
    assert residuals.com_max_m <= 1e-6
    assert residuals.pelvis_orientation_max_rad <= 1e-6
    assert residuals.joint_limit_violation_max_rad <= 1e-9
    _, q = playback.motion()
    lower, upper = fixed_plant.GetPositionLowerLimits(), fixed_plant.GetPositionUpperLimits()
    assert np.all(q >= lower - 1e-9) and np.all(q <= upper + 1e-9)


def test_feet_and_com_follow_the_plan_measured_independently(fixed_plant, straight):
    """Re-measure at every 10th sample: stance foot flat on its footstep, swing foot on its
    trajectory with a level sole, CoM on the LIP, rods closed."""
    plan, playback = straight
    kin = CassieKinematics(fixed_plant)
    context = fixed_plant.CreateDefaultContext()
    for phase in playback.phases:
        for time_s, q in zip(phase.times_s[::10], phase.q[::10], strict=True):
            sample = plan.sample(float(time_s))
            fixed_plant.SetPositions(context, q)
            for side, target, yaw in (
                (sample.stance_side, sample.stance_foot_m, sample.stance_yaw_rad),
                (sample.swing_side, sample.swing_foot_m, sample.swing_yaw_rad),
            ):
                front, rear = kin.contact_points_W(context, side).T
                np.testing.assert_allclose((front + rear) / 2, target, atol=1e-6)
                assert front[2] == pytest.approx(rear[2], abs=1e-6)  # sole level
                sole_yaw = math.atan2(front[1] - rear[1], front[0] - rear[0])
                assert sole_yaw == pytest.approx(yaw, abs=1e-6)
            np.testing.assert_allclose(
                kin.center_of_mass_W(context), sample.com_position_m, atol=1e-6
            )
            assert np.abs(kin.rod_closure_residual_m(context)).max() <= 1e-6


def test_pelvis_is_upright_and_heads_between_the_feet_when_turning(fixed_plant, turn):
    plan, playback = turn
    kin = CassieKinematics(fixed_plant)
    context = fixed_plant.CreateDefaultContext()
    times, q = playback.motion()
    for time_s, q_k in zip(times[::8], q[::8], strict=True):
        sample = plan.sample(float(time_s))
        fixed_plant.SetPositions(context, q_k)
        roll, pitch, yaw = kin.pelvis_rpy(context)
        assert abs(roll) <= 1e-9 and abs(pitch) <= 1e-9
        assert yaw == pytest.approx((sample.stance_yaw_rad + sample.swing_yaw_rad) / 2, abs=1e-9)
    fixed_plant.SetPositions(context, q[-1])  # between footsteps 2 (15 deg) and 3 (30 deg)
    assert math.degrees(kin.pelvis_rpy(context)[2]) == pytest.approx(22.5, abs=1e-6)
    assert playback.residuals.foot_position_max_m <= 1e-6


def test_samples_are_warm_started_on_one_continuous_branch(fixed_plant, straight):
    _, playback = straight
    _, q = playback.motion()
    joints = [CassieCoordinates(fixed_plant).q_index(n) for n in ("knee_left", "knee_right")]
    # At 200 Hz no joint jumps: the largest step is a few centiradians.
    assert np.abs(np.diff(q, axis=0)).max() < 0.05
    assert np.all(q[:, joints] < -0.7)  # knees stay bent the usual way


def test_unreachable_com_height_raises_with_the_time(fixed_plant):
    plan = generate_plan(scenario_from_dict(TOO_HIGH, default_name="too_high"))
    with pytest.raises(PlaybackError, match=r"no full-model pose at t = \d+\.\d+ s \(phase \d\)"):
        play_back(plan, plant=fixed_plant)


def test_replay_frames_are_subsampled_to_50_hz(straight):
    plan, playback = straight
    times, q = replay_frames(playback)
    np.testing.assert_allclose(np.diff(times), 0.02, atol=1e-12)
    assert times[0] == 0.0 and times[-1] == pytest.approx(plan.duration_s)
    assert q.shape == (len(times), 19)


def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "planning.lip", *args],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


@pytest.fixture(scope="module")
def full_model_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("lip_full_model")
    scenario = out / "short.yaml"
    scenario.write_text(yaml.safe_dump(SHORT_STRAIGHT))
    return _cli("--scenario", str(scenario), "--out", str(out), "--json"), out


@pytest.mark.slow
def test_cli_full_model_writes_html_and_json_with_the_keys(fixed_plant, full_model_run):
    result, out = full_model_run
    # the kinematic playback needs the ground to pull on a rear toe point near the end: an
    # honest status and exit code 4, with every output still written
    assert result.returncode == 4, result.stderr
    errors = [line for line in result.stderr.splitlines() if line.startswith("error")]
    assert errors == [errors[0]] and "pulling normal force" in errors[0]
    summary = json.loads(result.stdout)
    html, report_path = out / "short_full_model.html", out / "short_plan.json"
    assert summary["status"] == "limits_exceeded"
    assert [v["kind"] for v in summary["violations"]] == ["pulling_contact"]
    assert summary["outputs"]["html"] == str(html)
    assert 1e6 < html.stat().st_size < 10e6
    report = json.loads(report_path.read_text())
    assert report["status"] == "limits_exceeded"
    assert report["violations"] == summary["violations"]
    pulling = report["violations"][0]
    assert pulling["value"] == report["dynamics"]["min_normal_force_N"] < 0.0
    assert 0.0 <= pulling["time_s"] <= report["summary"]["duration_s"]
    playback = report["playback"]
    assert playback["sample_rate_hz"] == 200.0
    assert playback["samples"] == 3 * 81
    assert "not a dynamic simulation" in playback["kind"]
    assert playback["ik_residuals"]["foot_position_max_m"] <= 1e-3
    assert playback["ik_residuals"]["rod_closure_max_m"] <= 1e-6
    dynamics = report["dynamics"]
    assert set(dynamics["cost"]) >= {"total", "torque", "posture", "per_phase"}
    assert len(dynamics["cost"]["per_phase"]) == 3
    for key in (
        "max_torque_ratio",
        "torque_violation",
        "friction_violation_N",
        "unilateral_violation_N",
        "min_normal_force_N",
    ):
        assert math.isfinite(dynamics[key]), key
    motors = CassieCoordinates(fixed_plant).actuator_names
    assert list(dynamics["torque_ratio_by_motor"]) == motors
    assert max(dynamics["torque_ratio_by_motor"].values()) == dynamics["max_torque_ratio"]
    assert dynamics["torque_violation"] == pytest.approx(dynamics["max_torque_ratio"] - 1.0)
    assert dynamics["base_residual"]["max_force_N"] <= 1e-6
    assert summary["full_model"]["cost_total"] == pytest.approx(dynamics["cost"]["total"], rel=1e-6)


@pytest.mark.slow
def test_replay_shows_the_robot_in_chromium(full_model_run):
    result, out = full_model_run
    assert result.returncode == 4, result.stderr  # limits exceeded, the replay written
    image = screenshot(out / "short_full_model.html")
    assert cassie_pixel_fraction(image) > 0.002


@pytest.mark.slow
def test_cli_without_full_model_skips_it(tmp_path):
    scenario = tmp_path / "short.yaml"
    scenario.write_text(yaml.safe_dump(SHORT_STRAIGHT))
    result = _cli("--scenario", str(scenario), "--out", str(tmp_path), "--json", "--no-full-model")
    assert result.returncode == 0, result.stderr
    assert set(json.loads(result.stdout)["outputs"]) == {"png", "gif", "json"}
    report = json.loads((tmp_path / "short_plan.json").read_text())
    assert "playback" not in report and "dynamics" not in report


@pytest.mark.slow
def test_cli_reports_failed_ik_with_exit_code_3(tmp_path):
    scenario = tmp_path / "too_high.yaml"
    scenario.write_text(yaml.safe_dump(TOO_HIGH))
    result = _cli("--scenario", str(scenario), "--out", str(tmp_path), "--json")
    assert result.returncode == 3
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: no full-model pose at t = ")
    assert json.loads(result.stdout)["status"] == "ik_failed"
    report = json.loads((tmp_path / "too_high_plan.json").read_text())
    assert report["status"] == "ik_failed"
    assert report["playback"]["status"] == "failed"
    assert "dynamics" not in report
    assert not (tmp_path / "too_high_full_model.html").exists()
