"""Benchmark: the closed-loop walking targets, each run through ``python -m gaitlib.simulate``.

Run from the repository root::

    python -m bench.walking_targets [--library DIR] [--workers 2] [--out out/bench]

Runs (library controller and the 3D-LIP baseline where marked): 20 s at every speed of
-1, -0.75, ..., 1 m/s (both); the schedule 0 -> 0.5 -> 1.0 -> -0.5 -> 0 m/s, 5 s each;
lateral commands vy = +-0.3 m/s at 0 and 0.5 m/s, the diagonal commands (vx, vy) = (0.8, 0.2)
and (-0.5, -0.3) m/s, and a yaw rate of 0.3 rad/s at 0.5 m/s; a 50 N, 0.2 s lateral
push at 0.5 m/s (both); and a sweep of 0.2 s pushes in the four directions at 0.5 m/s for the
largest survived (both). Prints Markdown tables for ``docs/benchmarks.md`` and writes
``DIR/walking_targets.json``.
"""

from __future__ import annotations

import concurrent.futures
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml
from tqdm import tqdm

from common.cli import OneLineParser, atomic_write_text
from gaitlib.core.manifest import add_library_argument

SPEEDS_MPS = (-1.0, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 1.0)
CONTROLLERS = ("library", "lip")
PUSH_FORCES_N = (50, 100, 150, 200, 250, 300)
PUSH_DIRECTIONS = ("x", "-x", "y", "-y")
PUSH_SPEED_MPS = 0.5
LATERAL_COMMANDS_MPS = ((0.0, 0.3), (0.0, -0.3), (0.5, 0.3), (0.5, -0.3), (0.8, 0.2),
                        (-0.5, -0.3))  # fmt: skip
"""(vx, vy) commands (m/s): issue 15's lateral and diagonal targets."""


def _schedule_file(folder: Path, name: str, entries: list[dict]) -> Path:
    path = folder / f"{name}.yaml"
    path.write_text(yaml.safe_dump(entries))
    return path


def _runs(folder: Path) -> list[dict]:
    runs = []
    for controller in CONTROLLERS:
        for speed in SPEEDS_MPS:
            runs.append({"name": f"speed {speed:+.2f}", "controller": controller,
                         "args": ["--speed", str(speed), "--duration", "20"]})  # fmt: skip
    steps = [0.0, 0.5, 1.0, -0.5, 0.0]
    schedule = _schedule_file(folder, "steps", [{"time_s": 5.0 * i, "vx_mps": v}
                                                for i, v in enumerate(steps)])  # fmt: skip
    runs.append({"name": "schedule 0/0.5/1/-0.5/0", "controller": "library",
                 "args": ["--schedule", str(schedule), "--duration", "25"]})  # fmt: skip
    lateral_and_turning = [
        *((f"vx {vx:+.1f} vy {vy:+.1f}", {"vx_mps": vx, "vy_mps": vy})
          for vx, vy in LATERAL_COMMANDS_MPS),
        ("yaw rate 0.3", {"vx_mps": 0.5, "yaw_rate_radps": 0.3}),
    ]  # fmt: skip
    for name, command in lateral_and_turning:
        path = _schedule_file(folder, name.replace(" ", "_"),
                              [{"time_s": 0.0, **command}])  # fmt: skip
        runs.append({"name": name, "controller": "library",
                     "args": ["--schedule", str(path), "--duration", "20"]})  # fmt: skip
    for controller in CONTROLLERS:
        for direction in PUSH_DIRECTIONS:
            for force in PUSH_FORCES_N:
                runs.append({"name": f"push {force} N {direction}", "controller": controller,
                             "push": (force, direction),
                             "args": ["--speed", str(PUSH_SPEED_MPS), "--duration", "8",
                                      "--push", f"{force}:3.0:0.2:{direction}"]})  # fmt: skip
    return runs


def _simulate(run: dict, library: Path) -> dict:
    command = [sys.executable, "-m", "gaitlib.simulate", *run["args"], "--controller",
               run["controller"], "--library", str(library), "--json"]  # fmt: skip
    done = subprocess.run(command, capture_output=True, text=True, timeout=1800)
    if done.returncode not in (0, 1):
        return {**run, "error": done.stderr.strip().splitlines()[-1:]}
    try:
        return {**run, **json.loads(done.stdout)}
    except json.JSONDecodeError:
        return {**run, "error": [f"no JSON on stdout (exit {done.returncode})"]}


def _largest_survived(results: list[dict], controller: str, direction: str):
    survived = [r["push"][0] for r in results if r.get("push") and r["controller"] == controller
                and r["push"][1] == direction and not r.get("fell", True)]  # fmt: skip
    return max(survived) if survived else None


def main(argv: list[str] | None = None) -> None:
    parser = OneLineParser(prog="python -m bench.walking_targets",
                           description=__doc__.splitlines()[0])  # fmt: skip
    add_library_argument(parser)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=Path("out/bench"))
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as folder:
        runs = _runs(Path(folder))
        with concurrent.futures.ThreadPoolExecutor(args.workers) as pool:
            futures = [pool.submit(_simulate, run, args.library) for run in runs]
            results = [f.result() for f in tqdm(futures, desc="walking runs", disable=None)]
    pushes = {c: {d: _largest_survived(results, c, d) for d in PUSH_DIRECTIONS}
              for c in CONTROLLERS}  # fmt: skip
    args.out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(
        args.out / "walking_targets.json",
        json.dumps({"runs": results, "largest_push_survived_N": pushes}, indent=2),
    )
    print(
        "| run | controller | fell | mean speed (m/s) | RMSE last 5 s (m/s) | lateral (m/s) | "
        "lateral RMSE (m/s) | yaw rate (rad/s) | steps | max torque ratio | real-time factor |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in results:
        if r.get("push") and r["push"][0] != 50:
            continue
        if "error" in r:
            print(f"| {r['name']} | {r['controller']} | error: {r['error']} | | | | | | | | |")
            continue
        fell = f"yes, at {r['fall_time_s']:.1f} s" if r["fell"] else "no"
        print(
            f"| {r['name']} | {r['controller']} | {fell} | {r['mean_speed_mps']:+.3f} | "
            f"{r['speed_rmse_mps']:.3f} | {r['mean_lateral_speed_mps']:+.3f} | "
            f"{r['lateral_speed_rmse_mps']:.3f} | {r['mean_yaw_rate_radps']:+.3f} | "
            f"{r['steps']} | {r['max_torque_ratio']:.2f} | "
            f"{r['real_time_factor']:.2f} |"
        )
    print("\n| controller | " + " | ".join(PUSH_DIRECTIONS) + " |")
    print("|---|" + "---|" * len(PUSH_DIRECTIONS))
    for controller, by_direction in pushes.items():
        cells = [f"{v} N" if v is not None else f"< {PUSH_FORCES_N[0]} N"
                 for v in by_direction.values()]  # fmt: skip
        print(f"| {controller} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
