"""Library builds on a real dask cluster: a ``dask scheduler`` and two ``dask worker``
processes on localhost, started with the dask command-line tool for each test.

The default suite builds a small grid (2 speeds x 3 step heights) through ``gaitlib.build``'s
``main`` with the stand-in solver :func:`gaitlib_synthetic.traced_solve`, which the worker
processes import (``tests/`` is on their ``PYTHONPATH``). The slow test runs the real
``python -m gaitlib.build`` (an 8-knot IPOPT solve at each of 2 speeds, about a minute).
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from functools import partial
from pathlib import Path

import pytest
from cli_runner import run_main
from gaitlib_synthetic import traced_solve

import gaitlib.build as build_cli
from gaitlib.core.build_plan import GridPoint
from gaitlib.core.builder import build_library
from gaitlib.core.library import GaitLibrary
from gaitlib.core.manifest import Manifest
from optimize.config import HERMITE_SIMPSON as HS  # the references' transcription

TESTS = Path(__file__).resolve().parent
REPO = TESTS.parent
DASK = shutil.which("dask", path=str(Path(sys.executable).parent)) or shutil.which("dask")
"""The dask command-line tool of this interpreter's environment (or of the PATH)."""
START_TIMEOUT_S = 90.0
"""How long the scheduler and the workers may take to come up (imports on a busy machine)."""
STOP_TIMEOUT_S = 10.0
"""How long a process group may take to end after SIGTERM before it is sent SIGKILL."""
WORKERS = 2


@dataclass
class DaskCluster:
    """A running scheduler and its workers."""

    address: str
    """``tcp://127.0.0.1:<port>``."""
    worker_pids: list[int]
    """Process ids of the ``dask worker`` processes (without nanny: the workers themselves)."""


def _log_tail(path: Path, lines: int = 15) -> str:
    text = path.read_text(errors="replace").splitlines() if path.exists() else []
    return "\n".join(text[-lines:]) or "(empty)"


def _stop(process: subprocess.Popen) -> None:
    """End the process group of ``process`` (SIGTERM, then SIGKILL) and reap it."""
    for sig in (signal.SIGTERM, signal.SIGKILL):
        try:
            os.killpg(process.pid, sig)
        except ProcessLookupError:
            break
        try:
            process.wait(timeout=STOP_TIMEOUT_S)
            break
        except subprocess.TimeoutExpired:
            continue
    process.wait(timeout=STOP_TIMEOUT_S)


def _group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    return True


@contextmanager
def dask_cluster(folder: Path, workers: int = WORKERS) -> Iterator[DaskCluster]:
    """Start ``dask scheduler`` (a free localhost port, no dashboard) and ``workers`` ``dask
    worker`` processes (1 thread, no nanny), each in its own process group with its log in
    ``folder``; yield once every worker is registered; end every process group on exit, even
    after an error, and check that none is left.

    Raises:
        RuntimeError: a process exited, or the workers were not all registered within
            :data:`START_TIMEOUT_S` (the message holds the end of each log).
    """
    from distributed import Client

    env = {**os.environ, "OMP_NUM_THREADS": "1",
           "PYTHONPATH": os.pathsep.join([str(REPO), str(TESTS)])}  # fmt: skip
    scheduler_file = folder / "scheduler.json"
    processes: dict[str, tuple[subprocess.Popen, Path]] = {}

    def start(name: str, args: list[str]) -> subprocess.Popen:
        log = folder / f"{name}.log"
        with open(log, "wb") as out:
            process = subprocess.Popen([DASK, *args], stdin=subprocess.DEVNULL, stdout=out,
                                       stderr=subprocess.STDOUT, env=env, cwd=folder,
                                       start_new_session=True)  # fmt: skip
        processes[name] = (process, log)
        return process

    def failure(what: str) -> RuntimeError:
        logs = "\n".join(f"--- {name} (exit {p.poll()}):\n{_log_tail(log)}"
                         for name, (p, log) in processes.items())  # fmt: skip
        return RuntimeError(f"dask cluster: {what}\n{logs}")

    def check_running() -> None:
        for name, (process, _) in processes.items():
            if process.poll() is not None:
                raise failure(f"{name} exited with code {process.returncode}")

    deadline = time.monotonic() + START_TIMEOUT_S
    try:
        start("scheduler", ["scheduler", "--host", "127.0.0.1", "--port", "0",
                            "--no-dashboard", "--scheduler-file", str(scheduler_file)])  # fmt: skip
        address = None
        while address is None:
            check_running()
            if time.monotonic() > deadline:
                raise failure(f"no scheduler file {scheduler_file} after {START_TIMEOUT_S:g} s")
            try:
                address = json.loads(scheduler_file.read_text())["address"]
            except (OSError, ValueError, KeyError):
                time.sleep(0.1)
        for i in range(workers):
            start(f"worker{i}", ["worker", address, "--nworkers", "1", "--nthreads", "1",
                                 "--no-nanny", "--no-dashboard", "--name", f"worker{i}",
                                 "--local-directory", str(folder / f"worker{i}"),
                                 "--death-timeout", "30"])  # fmt: skip
        try:
            client = Client(address, timeout=max(1.0, deadline - time.monotonic()))
        except (OSError, TimeoutError) as e:
            raise failure(f"cannot connect to the scheduler {address}: {e}") from None
        with client:
            while len(client.scheduler_info(n_workers=-1)["workers"]) < workers:
                check_running()
                if time.monotonic() > deadline:
                    registered = len(client.scheduler_info(n_workers=-1)["workers"])
                    raise failure(f"{registered} of {workers} workers registered with "
                                  f"{address} after {START_TIMEOUT_S:g} s")  # fmt: skip
                time.sleep(0.1)
            pids = client.run(os.getpid)
        worker_pids = [processes[f"worker{i}"][0].pid for i in range(workers)]
        assert sorted(pids.values()) == sorted(worker_pids), (pids, worker_pids)
        yield DaskCluster(address, worker_pids)
    finally:
        for process, _ in reversed(processes.values()):
            _stop(process)
        left = [name for name, (p, _) in processes.items() if _group_alive(p.pid)]
        assert not left, f"dask processes left running: {left}"


@pytest.fixture()
def cluster(tmp_path):
    """A scheduler and two workers on localhost (:func:`dask_cluster`), ended after the test
    whatever its outcome."""
    if DASK is None:
        pytest.skip("the dask command-line tool (dask.distributed) is not installed")
    folder = tmp_path / "dask"
    folder.mkdir()
    with dask_cluster(folder) as running:
        yield running


def worker_of(pid: int) -> str:
    """The ``worker`` field a task run in process ``pid`` of this host records."""
    return f"{socket.gethostname()}:{pid}"


def test_a_grid_is_built_on_two_dask_worker_processes(cluster, tmp_path, capsys, monkeypatch):
    solve = partial(traced_solve, delay_s=0.2)  # long enough for the chains to overlap
    monkeypatch.setattr(build_cli, "build_library", partial(build_library, solve=solve))
    cache = tmp_path / "cache"
    argv = ["--speeds", "0,0.1", "--step-height", "-0.05:0.05:0.05", "--knots", "6",
            "--collocation", HS,
            "--executor", "dask", "--scheduler", cluster.address, "--workers", "2",
            "--cache", str(cache), "--json"]  # fmt: skip
    code, out, err = run_main(build_cli.main, argv, capsys)
    assert code == 0, err
    gaits = {GridPoint(g["speed_mps"], g["lateral_speed_mps"], g["step_height_m"]): g
             for g in json.loads(out)["gaits"]}  # fmt: skip
    assert len(gaits) == 6
    assert all(g["status"] == "solved" and not g["reused"] for g in gaits.values())
    # The plan: the centre cold, the speed line from it, then each speed's step heights
    # from that speed's flat gait; every one of them started from what the builder says.
    seeds = {GridPoint(0.0): None, GridPoint(0.1): GridPoint(0.0)} | {
        GridPoint(v, 0.0, h): GridPoint(v) for v in (0.0, 0.1) for h in (-0.05, 0.05)
    }
    for point, seed in seeds.items():
        expected = "cold" if seed is None else f"warm from {seed.label}"
        assert gaits[point]["initial_guess"] == expected, point
        start = "cold" if seed is None else seed.label
        assert gaits[point]["solver_status"].endswith(f" from {start}"), point
    # Every gait was solved in one of the two worker processes, and both took part.
    cluster_workers = {worker_of(pid) for pid in cluster.worker_pids}
    assert {g["worker"] for g in gaits.values()} == cluster_workers
    entries = Manifest.load(cache).entries
    assert {entry.stem: entry.worker for entry in entries.values()} == {
        point.stem: g["worker"] for point, g in gaits.items()
    }
    library = GaitLibrary.load(cache)
    assert library.speeds.tolist() == [0.0, 0.1]
    assert library.step_heights.tolist() == [-0.05, 0.0, 0.05]
    assert len(library.fits) == 6
    assert library.gait(0.1, step_height_m=0.05).problem.step_height_m == 0.05


def test_an_unreachable_scheduler_is_one_error_line(tmp_path):
    with socket.socket() as probe:  # a localhost port that nothing listens on
        probe.bind(("127.0.0.1", 0))
        address = f"tcp://127.0.0.1:{probe.getsockname()[1]}"
    started = time.monotonic()
    result = subprocess.run(
        [sys.executable, "-m", "gaitlib.build", "--speeds", "0", "--knots", "6",
         "--collocation", HS,
         "--executor", "dask", "--scheduler", address, "--scheduler-timeout", "1",
         "--cache", str(tmp_path)],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert result.returncode == 2 and len(lines) == 1, result.stderr
    assert lines[0].startswith(f"error: cannot connect to the dask scheduler {address}: ")
    assert "after 1 s" in lines[0]
    assert time.monotonic() - started < 60
    assert Manifest.load(tmp_path).entries == {}


@pytest.mark.slow
def test_the_real_build_command_solves_on_the_dask_workers(cluster, tmp_path):
    """``python -m gaitlib.build`` with IPOPT: 2 speeds of 8 knots, the second warm from the
    first, each in a worker process (about a minute)."""
    cache = tmp_path / "cache"
    result = subprocess.run(
        [sys.executable, "-m", "gaitlib.build", "--speeds", "0,0.1", "--knots", "8",
         "--collocation", HS,
         "--executor", "dask", "--scheduler", cluster.address, "--workers", "2",
         "--cache", str(cache), "--json"],
        capture_output=True, text=True, timeout=1200,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    gaits = json.loads(result.stdout)["gaits"]
    assert [(g["speed_mps"], g["status"]) for g in gaits] == [(0.0, "solved"), (0.1, "solved")]
    assert "IPOPT status 0" in gaits[1]["solver_status"]
    assert [g["initial_guess"] for g in gaits] == ["cold", "warm from +0.00 m/s"]
    assert {g["worker"] for g in gaits} <= {worker_of(pid) for pid in cluster.worker_pids}
    assert GaitLibrary.load(cache).speeds.tolist() == [0.0, 0.1]
