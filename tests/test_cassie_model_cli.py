"""``python -m cassie_model``: info figures, the standing replay, and bad input."""

from __future__ import annotations

import base64
import json
import re
import subprocess
import sys

import pytest
from browser import cassie_pixel_fraction, screenshot


def _run(*args, check=True):
    result = subprocess.run(
        [sys.executable, "-m", "cassie_model", *args], capture_output=True, text=True, timeout=300
    )
    if check:
        assert result.returncode == 0, result.stderr
    return result


def test_info_json_reports_the_done_figures():
    info = json.loads(_run("info", "--json").stdout)
    assert 32.8 <= info["total_mass_kg"] <= 33.4
    assert info["num_actuators"] == 10
    assert info["variants"] == {
        "compliant": {"positions": 23, "velocities": 22},
        "fixed": {"positions": 19, "velocities": 18},
    }
    assert [round(r["knee_rad"], 6) for r in info["leg_length"]][::17] == [-0.7, -2.4]
    assert info["leg_length_max_error_m"] <= 1e-3
    standing = info["standing"]
    assert standing["rod_closure_residual_m"] <= 1e-9
    assert max(standing["gravity_torque_ratio"].values()) < 1.0
    assert standing["pelvis_height_m"] == pytest.approx(1.007, abs=0.005)


@pytest.mark.parametrize(
    "args, message",
    [
        (["show", "--variant", "stiff", "--out", "x.html"], "invalid choice: 'stiff'"),
        (["info", "--knee", "-3"], "knee angle -3.0 rad is outside"),
        (["info", "--pelvis-height", "2"], "pelvis height 2.0 m is outside"),
        (["show", "--out", "/no/such/folder/x.html"], "cannot write /no/such/folder/x.html"),
    ],
)
def test_bad_input_gives_one_line_and_exit_code_2(args, message):
    result = _run(*args, check=False)
    assert result.returncode == 2
    lines = [line for line in result.stderr.splitlines() if not line.startswith("INFO:drake")]
    assert len(lines) == 1 and message in lines[0], result.stderr


@pytest.fixture(scope="module")
def standing_html(tmp_path_factory):
    out = tmp_path_factory.mktemp("show") / "standing.html"
    meta = json.loads(_run("show", "--out", str(out), "--json").stdout)
    assert meta["out"] == str(out)
    return out


def test_standing_html_is_self_contained_and_holds_the_meshes(standing_html):
    text = standing_html.read_text()
    assert "<html" in text and "http://" not in text.split("<script")[0]
    payload = b"".join(
        base64.b64decode(token) for token in re.findall(r"[A-Za-z0-9+/=]{200,}", text)
    )
    # pelvis + 8 links per leg + the knee springs, each an OBJ mesh
    assert payload.count(b"_meshfile_geometry") == 19
    for link in ("pelvis", "thigh_left", "tarsus_right", "toe_left"):
        assert f"/cassie/{link}".encode() in payload


@pytest.mark.slow
def test_standing_html_draws_the_robot_in_a_real_browser(standing_html, tmp_path):
    image = screenshot(standing_html)
    assert cassie_pixel_fraction(image) > 0.01  # the robot is drawn, in its colour
    blank = tmp_path / "blank.html"
    blank.write_text("<html><body style='background:#ddd'>no robot</body></html>")
    assert cassie_pixel_fraction(screenshot(blank)) == 0.0  # and the check can fail
