"""The cache folder format: manifest entries, checksums, verification by file name."""

from __future__ import annotations

import pytest
from gaitlib_synthetic import synthetic_gait

from gaitlib.core.manifest import Manifest, ManifestEntry, ManifestError, remove_temp_files, verify
from gaitlib.core.virtual_constraints import fit_gait
from optimize.config import HERMITE_SIMPSON as HS  # the references' transcription
from optimize.config import GaitProblem


@pytest.fixture()
def stored(tmp_path):
    gait = synthetic_gait(GaitProblem(collocation=HS, speed_mps=0.3, num_knots=6))
    manifest = Manifest(tmp_path)
    entry = manifest.store(gait, fit_gait(gait), stem="gait_p0_30", initial_guess="cold")
    return manifest, entry


def test_store_writes_three_checksummed_files_and_the_manifest(stored, tmp_path):
    manifest, entry = stored
    assert sorted(entry.sha256) == ["gait_p0_30.npz", "gait_p0_30.yaml", "gait_p0_30_fit.npz"]
    assert verify(entry, tmp_path) == []
    reloaded = Manifest.load(tmp_path)
    assert reloaded.entries == manifest.entries
    assert (
        reloaded.entries["gait_p0_30"].problem_key
        == GaitProblem(0.3, collocation=HS, num_knots=6).key()
    )
    assert entry.status == "solved" and entry.iterations == 7 and entry.cost["total"] > 0


def test_altered_and_missing_files_are_named(stored, tmp_path):
    _, entry = stored
    with open(tmp_path / "gait_p0_30.npz", "r+b") as f:
        f.seek(100)
        f.write(b"\x00\x01\x02")
    (tmp_path / "gait_p0_30_fit.npz").unlink()
    problems = verify(entry, tmp_path)
    assert problems == [
        "gait_p0_30.npz is altered or corrupt (SHA-256 differs from the manifest)",
        "gait_p0_30_fit.npz is missing",
    ]


def test_failed_gait_has_no_fit(tmp_path):
    gait = synthetic_gait(GaitProblem(collocation=HS, speed_mps=-0.3, num_knots=6), status="failed")
    entry = Manifest(tmp_path).store(gait, None, stem="gait_m0_30", initial_guess="cold")
    assert entry.status == "failed" and entry.fit_name is None
    assert sorted(entry.sha256) == ["gait_m0_30.npz", "gait_m0_30.yaml"]


def test_solved_gait_without_fit_is_refused(tmp_path):
    gait = synthetic_gait(GaitProblem(collocation=HS, speed_mps=0.3, num_knots=6))
    with pytest.raises(ValueError, match="needs its fit"):
        Manifest(tmp_path).store(gait, None, stem="gait_p0_30", initial_guess="cold")


def test_missing_manifest_is_empty_and_malformed_one_is_refused(tmp_path):
    assert Manifest.load(tmp_path).entries == {}
    (tmp_path / "manifest.yaml").write_text("entries: 3\n")
    with pytest.raises(ManifestError, match="manifest.yaml"):
        Manifest.load(tmp_path)
    (tmp_path / "manifest.yaml").write_text("format_version: 1\nentries:\n- {speed_mps: 1}\n")
    with pytest.raises(ManifestError):
        Manifest.load(tmp_path)


def test_unknown_status_is_refused(stored, tmp_path):
    manifest, entry = stored
    manifest.entries[entry.stem] = ManifestEntry(**{**vars(entry), "status": "maybe"})
    manifest.save()
    with pytest.raises(ManifestError, match="unknown status 'maybe'"):
        Manifest.load(tmp_path)


def test_stray_temporary_files_are_removed(stored, tmp_path):
    stray = tmp_path / ".gait_p0_40.npz.abc123.tmp"
    stray.write_bytes(b"partial")
    assert remove_temp_files(tmp_path) == [stray]
    assert not stray.exists() and (tmp_path / "gait_p0_30.npz").exists()
