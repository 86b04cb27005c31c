"""``python -m cassie_model``: report the model (``info``) or draw it standing (``show``)."""

from __future__ import annotations

from pathlib import Path

from tqdm import tqdm

from cassie_model.builder import VARIANTS, ModelError, make_plant
from cassie_model.coordinates import CassieCoordinates
from cassie_model.info import model_info
from cassie_model.standing import solve_standing_pose
from common.cli import OneLineParser, atomic_write_text, fail, print_json


def _add_pose_arguments(parser: OneLineParser) -> None:
    pose = parser.add_mutually_exclusive_group()
    pose.add_argument("--knee", type=float, default=None, help="knee angle (rad), default -1.2")
    pose.add_argument("--pelvis-height", type=float, default=None, help="pelvis height (m)")
    parser.add_argument("--stance-width", type=float, default=0.27, help="foot spacing (m)")


def _knee(args) -> float | None:
    return -1.2 if args.knee is None and args.pelvis_height is None else args.knee


def _info(args) -> None:
    stages = ["variants", "leg length", "standing pose", "static torques"]
    with tqdm(total=len(stages), desc="cassie_model info", disable=None, leave=False) as bar:

        def progress(stage: str) -> None:
            bar.set_postfix_str(stage)
            bar.update(1)

        info = model_info(
            knee_rad=_knee(args),
            pelvis_height_m=args.pelvis_height,
            stance_width_m=args.stance_width,
            progress=progress,
        )
    if args.json:
        print_json(info)
        return
    s = info["standing"]
    print(f"total mass {info['total_mass_kg']:.3f} kg, {info['num_actuators']} actuators")
    for v, n in info["variants"].items():
        print(f"  {v}: {n['positions']} positions, {n['velocities']} velocities")
    print(f"leg length: FK vs closed form, max error {info['leg_length_max_error_m'] * 1e3:.3f} mm")
    print(
        f"standing (knee {s['knee_rad']:.3f} rad): pelvis {s['pelvis_height_m']:.4f} m, "
        f"CoM {s['com_height_m']:.4f} m, rod residual {s['rod_closure_residual_m']:.1e} m"
    )
    for name, ratio in s["gravity_torque_ratio"].items():
        torque = s["gravity_torque_Nm"][name]
        print(f"  {name:16s} {torque:8.2f} N m  {100 * ratio:5.1f} % of limit")


def _show(args) -> None:
    from cassie_model.visualize import replay_html

    out = Path(args.out)
    if not out.parent.is_dir():
        fail(f"cannot write {out}: folder {out.parent} does not exist")
    pose = solve_standing_pose(
        knee_rad=_knee(args), pelvis_height_m=args.pelvis_height, stance_width_m=args.stance_width
    )
    q = pose.q
    if args.variant != "fixed":
        q = CassieCoordinates(make_plant(variant=args.variant)).transfer(
            q, CassieCoordinates(make_plant(variant="fixed"))
        )
    html = replay_html([0.0], q[:, None], variant=args.variant)
    try:
        atomic_write_text(out, html)
    except OSError as e:
        fail(f"cannot write {out}: {e.strerror}")
    result = {"out": str(out), "bytes": len(html), "pelvis_height_m": pose.pelvis_height_m}
    if args.json:
        print_json(result)
    else:
        print(f"wrote {out} ({len(html) / 1e6:.1f} MB)")


def main(argv: list[str] | None = None) -> None:
    parser = OneLineParser(prog="cassie_model", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=OneLineParser)
    info = sub.add_parser("info", help="masses, sizes, leg length check, standing pose")
    _add_pose_arguments(info)
    info.add_argument("--json", action="store_true", help="print JSON")
    show = sub.add_parser("show", help="write a meshcat HTML of the robot standing")
    _add_pose_arguments(show)
    show.add_argument("--variant", default="fixed", choices=VARIANTS, help="model variant")
    show.add_argument("--out", required=True, help="HTML file to write")
    show.add_argument("--json", action="store_true", help="print JSON")
    args = parser.parse_args(argv)
    try:
        {"info": _info, "show": _show}[args.command](args)
    except ModelError as e:
        fail(str(e))


if __name__ == "__main__":
    main()
