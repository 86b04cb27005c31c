"""Command-line options shared by the tools that solve gaits (``optimize.solve``,
``gaitlib.build``): a :class:`~optimize.config.GaitProblem` from a YAML file, and the flags that
override its knots, collocation and Hessian mode."""

from __future__ import annotations

import argparse
from pathlib import Path

from optimize.config import COLLOCATIONS, HESSIANS, MIN_KNOTS, GaitProblem, problem_from


def add_problem_options(parser: argparse.ArgumentParser) -> None:
    """``--config``, ``--knots``, ``--collocation``, ``--hessian`` and ``--compiled``."""
    parser.add_argument("--config", type=Path, default=None, help="GaitProblem YAML file")
    parser.add_argument("--knots", type=int, default=None, help=f"knots (>= {MIN_KNOTS})")
    parser.add_argument(
        "--collocation",
        choices=COLLOCATIONS,
        default=None,
        help="transcription between knots (default: the config's; lobatto needs odd --knots)",
    )
    parser.add_argument(
        "--hessian",
        choices=HESSIANS,
        default=None,
        help="IPOPT's Hessian: exact second derivatives (default) or lbfgs",
    )
    parser.add_argument(
        "--compiled",
        action="store_true",
        help="exact Hessian: CasADi functions compiled to C by gcc (cached on disk; the first "
        "solve of a transcription compiles for minutes)",
    )


def problem_from_options(args: argparse.Namespace) -> GaitProblem:
    """The ``--config`` problem (the default one without it) with the flags applied; not yet
    validated.

    Raises:
        ConfigError: the file cannot be read or holds a bad problem.
    """
    problem = problem_from(args.config)
    if args.knots is not None:
        problem.num_knots = args.knots
    if args.collocation is not None:
        problem.collocation = args.collocation
    if args.hessian is not None:
        problem.solver.hessian = args.hessian
    if args.compiled:
        problem.solver.compiled = True
    return problem
