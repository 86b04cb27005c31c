"""``python -m gaitlib.export``: the shipped library exported and read back without gaitlib.

The reader (:class:`PlainReader`) uses only the standard library and NumPy, as a program in
another language would: it evaluates the Bezier curves from their coefficients with binomial
coefficients and the feedforward by linear interpolation between knots. What it computes is
compared with ``GaitLibrary``'s own outputs and feedforward, mirrored for left stance as the
controller mirrors them.
"""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import inspect
import io
import json
import shutil
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from cli_runner import run_main

import gaitlib.export as export_cli
from cassie_model.contact import (
    CONSTRAINT_MIRROR_PERM,
    CONSTRAINT_MIRROR_SIGN,
    ContactMode,
)
from cassie_model.coordinates import CassieCoordinates
from cassie_model.kinematics import CassieKinematics
from cassie_model.outputs import OUTPUT_MIRROR_SIGN, virtual_outputs
from gaitlib.core.export import build_export
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import DEFAULT_CACHE_DIR, Manifest, ManifestEntry
from optimize.gait import Gait

POINTS = ((-0.7, 0.0, 0.0), (0.0, 0.0, 0.0), (0.9, 0.0, 0.0), (0.4, 0.2, 0.05),
          (-0.6, -0.3, -0.1), (1.0, 0.1, 0.1), (-1.0, 0.3, 0.0))
"""(vx m/s, vy m/s, step height m) compared: the speed line's and the grid's, corners too."""
PHASES = (0.0, 0.03, 0.2, 0.37, 0.5, 0.81, 0.99, 1.0)
TOLERANCE = 1e-12


class PlainReader:
    """An export folder read with the standard library (json, csv, hashlib, math) and NumPy
    only; its imports are inside the methods so that it runs on its own (see
    :func:`test_the_reader_needs_no_gaitlib`)."""

    def __init__(self, folder):
        import json
        from pathlib import Path

        import numpy as np

        self.folder = Path(folder)
        self.header = json.loads((self.folder / "header.json").read_text(encoding="utf-8"))
        with np.load(self.folder / "library.npz", allow_pickle=False) as data:
            self.arrays = {name: data[name] for name in data.files}

    def point(self, **axis_values):
        """The point index at the given axis values (exactly as the header lists them)."""
        for point in self.header["points"]:
            if point["axis_value"] == axis_values:
                return point["point"]
        raise KeyError(axis_values)

    def stance(self, name):
        return [s["name"] for s in self.header["stances"]].index(name)

    def outputs(self, point, stance, tau):
        """``(h (9,), dh/dtau (9,))`` from the Bezier coefficients, Bernstein form."""
        import math

        import numpy as np

        c = self.arrays["coefficients"][point, stance]
        n = len(c) - 1
        h = sum(math.comb(n, k) * tau**k * (1 - tau) ** (n - k) * c[k] for k in range(n + 1))
        dh = sum(
            n * math.comb(n - 1, k) * tau**k * (1 - tau) ** (n - 1 - k) * (c[k + 1] - c[k])
            for k in range(n)
        )
        return np.asarray(h), np.asarray(dh)

    def feedforward(self, point, stance, tau):
        """``(u_ff (10,) N m, lam_ff (7,) N)``, linear in phase between knots."""
        import numpy as np

        n = int(self.arrays["num_knots"][point, stance])
        phase = self.arrays["phase"][point, stance, :n]

        def at(profile):
            return np.array([np.interp(tau, phase, column) for column in profile[:n].T])

        return at(self.arrays["u_ff"][point, stance]), at(self.arrays["lam_ff"][point, stance])

    def csv_rows(self, name):
        import csv

        with open(self.folder / name, newline="", encoding="utf-8") as f:
            return list(csv.DictReader(f))

    def sha256_mismatches(self):
        """Files whose SHA-256 differs from the header's (missing ones included)."""
        import hashlib

        bad = []
        for entry in self.header["files"]:
            path = self.folder / entry["name"]
            if (
                not path.is_file()
                or hashlib.sha256(path.read_bytes()).hexdigest() != entry["sha256"]
            ):
                bad.append(entry["name"])
        return bad


@pytest.fixture(scope="module")
def library():
    return GaitLibrary.load(DEFAULT_CACHE_DIR)


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    """The shipped library exported by the command line; ``(folder, JSON summary)``."""
    out = tmp_path_factory.mktemp("export")
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout), pytest.raises(SystemExit) as exit_info:
        export_cli.main(["--out", str(out), "--json"])
        raise SystemExit(0)
    assert exit_info.value.code == 0
    return out, json.loads(stdout.getvalue())


@pytest.fixture(scope="module")
def reader(exported):
    return PlainReader(exported[0])


def _axis_values(reader, vx_mps, vy_mps=0.0, step_height_m=0.0):
    """The keyword arguments of :meth:`PlainReader.point` for the axes the export has."""
    values = {"vx_mps": vx_mps, "vy_mps": vy_mps, "step_height_m": step_height_m}
    return {axis["name"]: values[axis["name"]] for axis in reader.header["axes"]}


def _controller_slice(library, coords, point, stance):
    """``GaitLibrary.at`` as the controller uses it at ``point`` (vx, vy, h): for left stance
    the right-stance step at the opposite lateral speed, mirrored (outputs' roll and yaw and
    motors as ``WalkingController._slice`` does; the stance forces, which the controller does
    not use, by the contact constraints' mirror)."""
    vx, vy, h = point
    at = library.at(vx, h, vy if stance == "right" else -vy)
    if stance == "right":
        return at
    return dataclasses.replace(
        at,
        coefficients=at.coefficients * OUTPUT_MIRROR_SIGN,
        u_ff=coords.mirror_u(at.u_ff),
        lam_ff=at.lam_ff[:, CONSTRAINT_MIRROR_PERM] * CONSTRAINT_MIRROR_SIGN,
    )


@pytest.mark.parametrize("stance", ["right", "left"])
def test_the_export_reproduces_the_library(library, reader, fixed_plant, stance):
    coords = CassieCoordinates(fixed_plant)
    taus = [*PHASES, *library.fits[0].phase[[1, 7, 14]].tolist()]  # on knots too
    for point in POINTS:
        expected = _controller_slice(library, coords, point, stance)
        p, s = reader.point(**_axis_values(reader, *point)), reader.stance(stance)
        vx, vy, h = point
        step_time_s = library.nearest(vx, h, vy if stance == "right" else -vy).step_time_s
        assert reader.arrays["step_time_s"][p, s] == step_time_s
        for tau in taus:
            h, dh = reader.outputs(p, s, tau)
            h_ref, dh_ref = expected.outputs(tau)
            np.testing.assert_allclose(h, h_ref, rtol=0, atol=TOLERANCE)
            np.testing.assert_allclose(dh, dh_ref, rtol=0, atol=TOLERANCE)
            u, lam = reader.feedforward(p, s, tau)
            u_ref, lam_ref = expected.feedforward(tau)
            np.testing.assert_allclose(u, u_ref, rtol=0, atol=TOLERANCE)
            np.testing.assert_allclose(lam, lam_ref, rtol=0, atol=TOLERANCE)


def test_the_header_checksums_match_the_files(exported, reader, tmp_path):
    folder, summary = exported
    assert reader.sha256_mismatches() == []
    tampered = shutil.copytree(folder, tmp_path / "tampered")
    with open(tampered / "u_ff.csv", "a", encoding="utf-8") as f:
        f.write("\n")
    assert PlainReader(tampered).sha256_mismatches() == ["u_ff.csv"]
    listed = {f["name"] for f in reader.header["files"]}
    on_disk = {p.name for p in folder.iterdir()}
    assert on_disk == listed | {"header.json"}
    assert listed == {"library.npz", "points.csv", "coefficients.csv", "phase.csv", "u_ff.csv",
                      "lam_ff.csv"}  # fmt: skip
    # the JSON summary names every file, the header included, with its size and hash
    for entry in summary["files"]:
        data = (folder / entry["name"]).read_bytes()
        assert entry["bytes"] == len(data)
        assert entry["sha256"] == hashlib.sha256(data).hexdigest()
    assert [f["name"] for f in summary["files"]][-1] == "header.json"


def test_the_csv_files_carry_the_npz_numbers(reader):
    a = reader.arrays
    outputs, actuators = a["output_names"].tolist(), a["actuator_names"].tolist()
    constraints, stances = a["constraint_names"].tolist(), a["stance_names"].tolist()

    def key(row):
        p, s = int(row["point"]), stances.index(row["stance"])
        for j, axis in enumerate(reader.header["axes"]):
            assert int(row[f"{axis['name']}_index"]) == a["point_axis_index"][p, j]
            assert float(row[axis["name"]]) == a["point_axis_value"][p, j]
        return p, s

    def rebuild(name, shape, column, index_of):
        array = np.full(shape, np.nan)
        rows = reader.csv_rows(name)
        for row in rows:
            array[(*key(row), *index_of(row))] = float(row[column])
        return array, len(rows)

    def knot(row):
        return (int(row["knot"]),)

    def coefficient(row):
        return int(row["bezier_index"]), outputs.index(row["output"])

    def torque(row):
        return int(row["knot"]), actuators.index(row["actuator"])

    def force(row):
        return int(row["knot"]), constraints.index(row["constraint"])

    for name, array, column, index_of in (
        ("coefficients.csv", "coefficients", "value", coefficient),
        ("phase.csv", "phase", "phase", knot),
        ("u_ff.csv", "u_ff", "torque_Nm", torque),
        ("u_ff.csv", "phase", "phase", knot),
        ("lam_ff.csv", "lam_ff", "force_N", force),
        ("lam_ff.csv", "phase", "phase", knot),
    ):
        values, rows = rebuild(name, a[array].shape, column, index_of)
        np.testing.assert_array_equal(values, a[array], err_msg=f"{name} {column}")
        if array != "phase":
            # one row per number, none repeated (a stance the library lacks is NaN, no row)
            assert rows == np.count_nonzero(~np.isnan(a[array]))
    points = reader.csv_rows("points.csv")
    assert len(points) == a["step_time_s"].size
    for row in points:
        p, s = key(row)
        np.testing.assert_array_equal(float(row["step_time_s"]), a["step_time_s"][p, s])
        assert int(row["num_knots"]) == a["num_knots"][p, s]
        assert int(row["degree"]) == a["coefficients"].shape[2] - 1
        assert row["problem_key"] == a["point_problem_key"][p]


def test_the_header_states_grid_provenance_and_units(reader, library):
    header, a = reader.header, reader.arrays
    manifest = Manifest.load(DEFAULT_CACHE_DIR).sorted_entries()
    assert header["format"] == "gaitlib-export" and header["format_version"] == 1
    names = {"vx_mps": "speed_mps", "vy_mps": "lateral_speed_mps",
             "step_height_m": "step_height_m"}  # fmt: skip
    assert [(axis["name"], axis["unit"]) for axis in header["axes"]] == [
        ("vx_mps", "m/s"), ("vy_mps", "m/s"), ("step_height_m", "m")]  # fmt: skip
    for axis in header["axes"]:
        stored = sorted({e.point[names[axis["name"]]] for e in manifest})
        assert axis["values"] == stored == a[f"axis_{axis['name']}"].tolist()
    solved = [e for e in manifest if e.status == "solved"]
    assert [p["problem_key"] for p in header["points"]] == [e.problem_key for e in solved]
    assert a["point_problem_key"].tolist() == [e.problem_key for e in solved]
    for p, entry in zip(header["points"], solved, strict=True):
        assert p["axis_value"] == {axis: entry.point[field] for axis, field in names.items()}
    assert [s["stem"] for s in header["skipped"]] == [
        e.stem for e in manifest if e.status != "solved"]  # fmt: skip
    assert len(header["points"]) == len(library.fits)
    assert header["source"]["library_folder"] == str(DEFAULT_CACHE_DIR.resolve())
    assert header["gaitlib"]["version"] == "0.1.0"
    git = header["gaitlib"]["git"]
    if git is not None:
        assert len(git["commit"]) == 40 and isinstance(git["dirty"], bool)
    assert header["created_utc"].endswith("+00:00")
    assert [o["unit"] for o in header["outputs"]] == a["output_units"].tolist()
    assert [s["source"] for s in header["stances"]] == ["stored", "mirrored"]
    assert header["bezier_degree"] == a["coefficients"].shape[2] - 1
    # every array in the NPZ is described, with as many dimensions as it has
    for name, array in a.items():
        described = header["arrays"]["axis_<name>" if name.startswith("axis_") else name]
        assert len(described["dims"]) == array.ndim, name


def test_the_header_mirror_rule_maps_right_to_left(reader):
    """The rule as the header states it, applied by a reader to the right stance at the
    opposite lateral speed, gives the exported left stance."""
    a, rule = reader.arrays, reader.header["mirror"]
    right, left = reader.stance("right"), reader.stance("left")
    def flipped(values):
        return dict(values, vy_mps=-values["vy_mps"] + 0.0) if "vy_mps" in values else values

    index = {tuple(p["axis_value"].items()): p["point"] for p in reader.header["points"]}
    pairs = [(p["point"], index.get(tuple(flipped(p["axis_value"]).items())))
             for p in reader.header["points"]]  # fmt: skip
    # a point whose opposite lateral speed failed has no left stance
    assert all(np.isnan(a["step_time_s"][p, left]) for p, o in pairs if o is None)
    points, opposite = zip(*[(p, o) for p, o in pairs if o is not None], strict=True)
    points, opposite = list(points), list(opposite)
    for array, kind, names in (("coefficients", "outputs", a["output_names"]),
                               ("u_ff", "actuators", a["actuator_names"]),
                               ("lam_ff", "constraints", a["constraint_names"])):  # fmt: skip
        names = names.tolist()
        assert [r["name"] for r in rule[kind]] == names
        source = [names.index(r["from"]) for r in rule[kind]]
        sign = np.array([r["sign"] for r in rule[kind]])
        np.testing.assert_array_equal(
            a[array][points, left], a[array][opposite, right][..., source] * sign,
            err_msg=array,
        )


def test_the_mirror_is_the_physical_one(fixed_plant):
    """The mirrored gait is the mirror image: its outputs at the mirrored state, the torques'
    and the stance forces' generalized forces are those of the stored gait, mirrored."""
    coords, kin = CassieCoordinates(fixed_plant), CassieKinematics(fixed_plant)
    context = fixed_plant.CreateDefaultContext()
    B = fixed_plant.MakeActuationMatrix()
    contact = {side: ContactMode(fixed_plant, side) for side in ("right", "left")}
    gait = Gait.load(DEFAULT_CACHE_DIR / "gait_p0_50")
    assert gait.problem.stance == "right"
    for k in (0, len(gait.q) // 2, len(gait.q) - 1):  # lift-off, mid-step, touchdown
        q, q_mirror = gait.q[k], coords.mirror_q(gait.q[k])
        h = virtual_outputs(kin, coords, context, q, "right")
        h_mirror = virtual_outputs(kin, coords, context, q_mirror, "left")
        # the leg angles of the mirrored state round differently, at ~1e-11 rad
        np.testing.assert_allclose(h_mirror, h * OUTPUT_MIRROR_SIGN, rtol=0, atol=1e-10)
        u, lam = gait.u[k], gait.lam[k]
        np.testing.assert_allclose(B @ coords.mirror_u(u), coords.mirror_v(B @ u), atol=1e-12)
        fixed_plant.SetPositions(context, q)
        _, J_right, _ = contact["right"].evaluate(context, with_bias=False)
        fixed_plant.SetPositions(context, q_mirror)
        _, J_left, _ = contact["left"].evaluate(context, with_bias=False)
        lam_mirror = lam[CONSTRAINT_MIRROR_PERM] * CONSTRAINT_MIRROR_SIGN
        np.testing.assert_allclose(
            J_left.T @ lam_mirror, coords.mirror_v(J_right.T @ lam), rtol=0, atol=1e-7
        )  # kinematics of the mirrored state round at ~1e-11 relative; forces are ~400 N


def test_failed_gaits_are_listed_as_skipped(library):
    failed = ManifestEntry(speed_mps=1.1, problem_key="0" * 16, stem="gait_p1_10",
                           status="failed", solver_status="kIterationLimit (solver code -1)",
                           initial_guess="warm from +1.00 m/s", cost={}, solve_time_s=1.0,
                           iterations=3000)  # fmt: skip
    with_failure = GaitLibrary(library.fits, folder=library.folder,
                               entries=[*library.entries, failed])  # fmt: skip
    export = build_export(with_failure)
    values = {axis.name: list(axis.values) for axis in export.axes}
    assert values["vx_mps"][-1] == 1.1
    assert export.num_points == len(library.fits)
    at = {name: {"vx_mps": 1.1}.get(name, 0.0) for name in values}
    assert [s for s in export.skipped if s["stem"] == "gait_p1_10"] == [{
        "axis_index": {name: values[name].index(value) for name, value in at.items()},
        "axis_value": at,
        "problem_key": "0" * 16,
        "stem": "gait_p1_10",
        "reason": "failed: kIterationLimit (solver code -1)",
    }]  # fmt: skip


def test_the_reader_needs_no_gaitlib(exported, reader, library):
    """:class:`PlainReader` run in an isolated interpreter: no project module is loaded."""
    folder, _ = exported
    source = textwrap.dedent(inspect.getsource(PlainReader))
    script = source + textwrap.dedent(f"""
        import sys, json
        r = PlainReader({str(folder)!r})
        h, _ = r.outputs(r.point(**{_axis_values(reader, 0.0)!r}), r.stance("right"), 0.5)
        project = {{"gaitlib", "cassie_model", "optimize", "control", "planning", "common"}}
        loaded = sorted(m for m in sys.modules if m.split(".")[0] in project)
        print(json.dumps({{"h": h.tolist(), "loaded": loaded}}))
        """)
    done = subprocess.run([sys.executable, "-I", "-c", script], capture_output=True, text=True,
                          check=True, cwd=folder)  # fmt: skip
    result = json.loads(done.stdout)
    assert result["loaded"] == []
    h_ref, _ = library.at_speed(0.0).outputs(0.5)
    np.testing.assert_allclose(result["h"], h_ref, rtol=0, atol=TOLERANCE)


def test_a_bad_out_is_refused_in_one_line(tmp_path, capsys):
    a_file = tmp_path / "a_file"
    a_file.write_text("not a folder")
    code, out, err = run_main(export_cli.main, ["--out", str(a_file)], capsys)
    assert (code, out, len(err)) == (2, "", 1)
    assert "not a folder" in err[0]
    code, _, err = run_main(export_cli.main, ["--out", str(a_file / "below")], capsys)
    assert (code, len(err)) == (2, 1)
    assert "cannot write outputs" in err[0]
    assert a_file.read_text() == "not a folder"


def test_a_missing_library_is_refused_in_one_line(tmp_path, capsys):
    argv = ["--out", str(tmp_path / "out"), "--library", str(tmp_path)]
    code, _, err = run_main(export_cli.main, argv, capsys)
    assert (code, len(err)) == (2, 1)
    assert "no manifest.yaml" in err[0]


def test_help(capsys):
    code, out, _ = run_main(export_cli.main, ["--help"], capsys)
    assert code == 0
    assert "--out" in out and "--library" in out and "--json" in out
