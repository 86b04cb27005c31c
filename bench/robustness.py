"""Benchmark: walking on ground and plants the controller was not planned for.

Run from the repository root::

    python -m bench.robustness [--speeds 0.5,0] [--duration 20] [--limits] [--workers 2]
                               [--library DIR] [--out out/bench/robustness] [--json]

Every run is ``python -m gaitlib.simulate --speed S --duration D --json`` with a
``--terrain`` and a ``--plant-config`` YAML (:class:`control.simulation.SimulationConfig`
keys), on the library controller, which is told of neither. Conditions: flat ground; slopes of
+5 and -5 deg (uphill and downhill along the walking direction) and a 3 deg side slope; 1.5 cm
bumps on ten seeded fields; link masses +-10 %; a pelvis payload of 20 % of the robot's mass;
knee and heel spring stiffness +-20 %; ground friction 0.4; estimate noise of 1 mm (positions)
and 0.05 rad/s (velocities) with a 1 ms delay. Per run: fell (and when), mean speed and speed
RMSE against the command over the last 5 s.

``--limits`` adds the failure boundary of each condition's parameter: the largest value walked
for ``--limit-duration`` s without a fall at the first of ``--speeds``, by bisection
(:func:`control.robustness.largest_survived`, ``LIMIT_ITERATIONS`` halvings of the range
in ``LIMITS``). Prints Markdown tables for ``docs/benchmarks.md`` and writes
``DIR/robustness.json``.
"""

from __future__ import annotations

import concurrent.futures
import json
import math
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml
from tqdm import tqdm

from cassie_model.builder import make_plant
from common.cli import OneLineParser, atomic_write_text, bounded_int, fail, prepare_outputs
from control.robustness import largest_survived
from gaitlib.core.manifest import add_library_argument

PAYLOAD_FRACTION = 0.2
"""The pelvis payload as a fraction of the simulated robot's mass (:func:`robot_mass_kg`)."""
BUMP_FIELDS = 10
"""Seeded bump fields walked."""


def conditions(robot_mass_kg: float) -> list[tuple[str, str, dict]]:
    """(name, terrain, plant-config keys) of every run (module docstring); the payload is
    ``PAYLOAD_FRACTION`` of ``robot_mass_kg``."""
    return [
        ("flat", "flat", {}),
        ("slope +5 deg (uphill)", "slope:5", {}),
        ("slope -5 deg (downhill)", "slope:-5", {}),
        ("side slope 3 deg", "side_slope:3", {}),
        *[(f"bumps 1.5 cm, field {k}", f"bumps:0.015:{k}", {}) for k in range(BUMP_FIELDS)],
        ("link masses +10 %", "flat", {"link_mass_scale": 1.1}),
        ("link masses -10 %", "flat", {"link_mass_scale": 0.9}),
        ("pelvis payload +20 % of the mass", "flat",
         {"pelvis_payload_kg": PAYLOAD_FRACTION * robot_mass_kg}),
        ("springs +20 %", "flat", {"spring_stiffness_scale": 1.2}),
        ("springs -20 %", "flat", {"spring_stiffness_scale": 0.8}),
        ("friction 0.4", "flat", {"friction_coefficient": 0.4}),
        ("noise 1 mm, 0.05 rad/s, delay 1 ms", "flat",
         {"position_noise_std": 0.001, "velocity_noise_std": 0.05, "estimate_delay_steps": 2}),
    ]  # fmt: skip


LIMITS = {
    "uphill slope (deg)": (0.0, 20.0, lambda x: ("slope:" + f"{x:.4f}", {})),
    "downhill slope (deg)": (0.0, 20.0, lambda x: ("slope:" + f"{-x:.4f}", {})),
    "side slope (deg)": (0.0, 20.0, lambda x: ("side_slope:" + f"{x:.4f}", {})),
    "bump height (m), field 0": (0.0, 0.12, lambda x: (f"bumps:{x:.5f}:0", {})),
    "link mass scale, above 1": (0.0, 1.0, lambda x: ("flat", {"link_mass_scale": 1 + x})),
    "link mass scale, below 1": (0.0, 0.85, lambda x: ("flat", {"link_mass_scale": 1 - x})),
    "pelvis payload (kg)": (0.0, 40.0, lambda x: ("flat", {"pelvis_payload_kg": x})),
    "spring scale, above 1": (0.0, 4.0, lambda x: ("flat", {"spring_stiffness_scale": 1 + x})),
    "spring scale, below 1": (0.0, 0.85, lambda x: ("flat", {"spring_stiffness_scale": 1 - x})),
    "friction, below 0.6": (0.0, 0.59, lambda x: ("flat", {"friction_coefficient": 0.6 - x})),
    "estimate delay (ms)": (0.0, 40.0, lambda x: ("flat", {"estimate_delay_steps": round(2 * x)})),
}  # fmt: skip
"""Per boundary: the searched range of x and the (terrain, plant-config keys) of a value x
(scales stay within SimulationConfig's [0.1, 10])."""
LIMIT_ITERATIONS = 5
"""Bisection halvings of each boundary's range."""


def robot_mass_kg() -> float:
    """Total mass of the simulated (compliant) Cassie model (kg)."""
    plant = make_plant(variant="compliant")
    return float(plant.CalcTotalMass(plant.CreateDefaultContext()))


def walk(library: Path, speed_mps: float, duration_s: float, terrain: str, plant: dict) -> dict:
    """One ``gaitlib.simulate`` run (in a subprocess); its JSON summary with the wall time."""
    with tempfile.TemporaryDirectory() as folder:
        config = Path(folder) / "plant.yaml"
        config.write_text(yaml.safe_dump(plant) if plant else "{}\n")
        command = [sys.executable, "-m", "gaitlib.simulate", "--speed", str(speed_mps),
                   "--duration", str(duration_s), "--library", str(library),
                   "--terrain", terrain, "--plant-config", str(config), "--json"]  # fmt: skip
        tic = time.perf_counter()
        done = subprocess.run(command, capture_output=True, text=True, check=False)
        wall = time.perf_counter() - tic
    if done.returncode not in (0, 1):  # gaitlib.simulate: 0 walked the whole run, 1 fell
        raise RuntimeError(f"{' '.join(command)} exited {done.returncode}: {done.stderr[-400:]}")
    summary = json.loads(done.stdout)
    return {key: summary[key] for key in ("fell", "fall_time_s", "mean_speed_mps",
                                          "speed_rmse_mps", "max_torque_ratio", "steps",
                                          "real_time_factor")} | {"wall_s": wall}  # fmt: skip


def limit(library: Path, name: str, speed_mps: float, duration_s: float) -> dict:
    """The failure boundary of one parameter (module docstring)."""
    low, high, condition = LIMITS[name]
    runs = []

    def survives(x: float) -> bool:
        terrain, plant = condition(low + x)
        result = walk(library, speed_mps, duration_s, terrain, plant)
        runs.append({"x": low + x, **result})
        return not result["fell"]

    found = largest_survived(survives, high - low, LIMIT_ITERATIONS)
    return {"name": name, "speed_mps": speed_mps, "duration_s": duration_s,
            "largest_walked": low + found.survived,
            "smallest_failed": None if found.failed is None else low + found.failed,
            "runs": runs}  # fmt: skip


def _float_list(text: str) -> list[float]:
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        fail(f"--speeds {text!r}: not a comma list of numbers")
    if not values or not all(math.isfinite(v) and -1.0 <= v <= 1.0 for v in values):
        fail(f"--speeds {text!r}: every speed must lie in [-1, 1] m/s")
    return values


def _tables(runs: list[dict], limits: list[dict]) -> str:
    lines = ["| condition | speed (m/s) | fell | mean speed (m/s) | speed RMSE (m/s) | "
             "max torque / limit |", "|---|---|---|---|---|---|"]  # fmt: skip
    for run in runs:
        fell = f"at {run['fall_time_s']:.1f} s" if run["fell"] else "no"
        lines.append(f"| {run['condition']} | {run['speed_mps']:+.2f} | {fell} | "
                     f"{run['mean_speed_mps']:+.3f} | {run['speed_rmse_mps']:.3f} | "
                     f"{run['max_torque_ratio']:.2f} |")  # fmt: skip
    if limits:
        lines += ["", "| boundary | speed (m/s) | run (s) | largest walked | smallest fell |",
                  "|---|---|---|---|---|"]  # fmt: skip
        for row in limits:
            failed = "none in range" if row["smallest_failed"] is None else (
                f"{row['smallest_failed']:.4g}")  # fmt: skip
            lines.append(f"| {row['name']} | {row['speed_mps']:+.2f} | {row['duration_s']:.0f} | "
                         f"{row['largest_walked']:.4g} | {failed} |")  # fmt: skip
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = OneLineParser(prog="python -m bench.robustness", description=__doc__.splitlines()[0])
    parser.add_argument("--speeds", default="0.5,0", help="commanded speeds (m/s, comma list)")
    parser.add_argument("--duration", type=float, default=20.0, help="run length (s)")
    parser.add_argument("--limits", action="store_true", help="also bisect each boundary")
    parser.add_argument("--limit-duration", type=float, default=10.0,
                        help="run length of a boundary probe (s)")  # fmt: skip
    parser.add_argument("--workers", type=bounded_int(1, 64), default=2)
    add_library_argument(parser)
    parser.add_argument("--out", type=Path, default=Path("out/bench/robustness"))
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    args = parser.parse_args(argv)
    speeds = _float_list(args.speeds)
    for name in ("duration", "limit_duration"):
        value = getattr(args, name)
        if not (math.isfinite(value) and 1.0 <= value <= 600.0):
            fail(f"--{name.replace('_', '-')} {value}: must lie in [1, 600] s")
    prepare_outputs(folders=[args.out])
    tic = time.perf_counter()
    mass_kg = robot_mass_kg()
    jobs = [(name, speed, terrain, plant) for speed in speeds
            for name, terrain, plant in conditions(mass_kg)]  # fmt: skip
    with concurrent.futures.ThreadPoolExecutor(args.workers) as pool:
        futures = [pool.submit(walk, args.library, speed, args.duration, terrain, plant)
                   for _, speed, terrain, plant in jobs]  # fmt: skip
        limit_futures = [pool.submit(limit, args.library, name, speeds[0], args.limit_duration)
                         for name in (LIMITS if args.limits else ())]  # fmt: skip
        runs = [{"condition": name, "speed_mps": speed, "terrain": terrain, "plant": plant,
                 **future.result()}
                for (name, speed, terrain, plant), future in
                zip(jobs, tqdm(futures, desc="runs", disable=None), strict=True)]  # fmt: skip
        limits = [f.result() for f in tqdm(limit_futures, desc="boundaries", disable=None)]
    report = {"machine": platform.processor() or platform.machine(), "robot_mass_kg": mass_kg,
              "duration_s": args.duration,
              "wall_s": time.perf_counter() - tic, "runs": runs, "limits": limits}  # fmt: skip
    atomic_write_text(args.out / "robustness.json", json.dumps(report, indent=2))
    print(json.dumps(report, indent=2) if args.json else _tables(runs, limits))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
