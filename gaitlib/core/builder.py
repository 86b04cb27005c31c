"""Build a gait library: solve the planned speeds in workers, fit them, keep the cache whole.

Order: the speed nearest zero first, then the outward warm-start chains in parallel
(:mod:`gaitlib.core.build_plan`). Each solve is one task in a worker (a spawned process, a
dask.distributed worker, or this process); the parent hands every task its initial guesses,
and is the only writer of the cache: when a task ends, the parent writes its gait, fit and
manifest entry (:meth:`gaitlib.core.manifest.Manifest.store`) before it submits the next speed of
that chain. A kill at any instant therefore leaves a cache whose manifest names only complete,
checksummed files, and a rerun resumes: a speed whose entry has the same problem key, is
solved and passes its checksums is reused (unless ``force``; fitted again in the parent if the
fit settings changed); anything else is solved again.

Each speed is first solved from the guess ``first_guess`` names: ``warm`` (the default: a
primal-dual warm start from the chain's previous gait, 0.1 m/s away, its decision vector and
IPOPT multipliers) or ``cold`` (the standing-pose guess); docs/benchmarks.md gives both
builds' times. With ``cold`` the centre speed does not hold the chains back: it heads the
first chain.
A worker whose chains are done takes over the outer half of the longest unfinished chain
(if at least :data:`MIN_STEAL_SPEEDS` speeds are left in it): it solves the outermost speed
cold and works inward while the chain's own worker goes on outward, so that one chain slowed
by its cold retries does not hold the whole build back.
When all speeds are done, a gait whose cost lies more than 1 % above the line through its
neighbours' costs (a poorer local optimum) is re-solved warm from each neighbour, and the
cheapest valid of the three is kept (:meth:`_Build.resolve_outliers`).
Last, every lateral pair is made whole: the right steps stored at +vy and -vy must be the two
steps of one two-step gait, but they come from two solves, which may find different optima;
where they do not join (:func:`pair_mismatches`), the cheaper point is solved again warm from
itself and its other step replaces the costlier point's gait (:meth:`_Build.resolve_pairs`).
A failed solve is retried once from the other guess: cold if it was warm, else warm from the
previous gait of its chain or the nearest solved neighbouring speed (if there is one). If that
fails too, the speed is recorded ``failed`` with the solver's reason, and the next speed of
its chain warm-starts from the last gait of the chain that did solve.
"""

from __future__ import annotations

import concurrent.futures
import copy
import fcntl
import multiprocessing
import os
import socket
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import asdict, dataclass, field
from pathlib import Path

from gaitlib.core.build_plan import Chain, GridPoint, grid_plan, split_jobs
from gaitlib.core.manifest import Manifest, ManifestEntry, remove_temp_files, verify
from gaitlib.core.virtual_constraints import FitConfig, GaitFit, fit_gait
from optimize.config import GaitProblem
from optimize.dircon import StepModel
from optimize.gait import Gait
from optimize.solver import solve_gait, solve_gait_pair
from optimize.validate import PERIODICITY_TOLERANCE, validate_pair

EXECUTORS = ("process", "dask", "inline")
FIRST_GUESSES = ("cold", "warm")
"""Where solves run: spawned worker processes, a dask.distributed cluster, or this process."""
SCHEDULER_TIMEOUT_S = 20.0
"""How long (s) a build waits to connect to a given dask scheduler before it gives up."""
MIN_STEAL_SPEEDS = 3
"""An idle worker takes over part of a chain only if at least this many speeds are left in
it: it starts cold (about 2 to 4 warm solves' time), so taking 1 of 2 would not pay."""
OUTLIER_COST_MARGIN = 0.01
"""A gait whose cost lies more than this fraction above the line through its two
neighbours' costs is re-solved warm from each of them (:meth:`_Build.resolve_outliers`)."""
OUTLIER_LABEL = "outlier re-solved"
"""Marks, in a gait's ``initial_guess``, that the outlier pass re-solved it."""
ACCEPTED_DENSE_VIOLATION = 1e-3
"""A solved gait enters the library only if its worst dense-grid violation (in each
constraint's units) is at most this; otherwise it counts as a failed attempt."""

PAIR_LABEL = "the other step of"
"""Begins the ``initial_guess`` of a gait stored by the pair pass: the other step of its mirror
point's two-step solve (:meth:`_Build.resolve_pairs`)."""

SolveFunction = Callable[..., Gait]
"""``solve(problem, *, warm_start=None) -> Gait``, like :func:`optimize.solver.solve_gait`;
a module-level function, so that worker processes can import it."""
PairSolveFunction = Callable[..., tuple[Gait, Gait]]
"""``solve_pair(problem, *, warm_start=None) -> (a, b)``, like
:func:`optimize.solver.solve_gait_pair`: a two-step gait's right step and the right step of its
mirror image."""


class BuildError(RuntimeError):
    """The build cannot start: the cache is busy or the executor cannot be reached."""


@dataclass
class GaitResult:
    """What the build did for one grid point (a speed, on flat ground)."""

    speed_mps: float
    status: str
    """``solved`` or ``failed``."""
    cost: dict[str, float]
    """``total``, ``torque``, ``posture`` (N^2 m^2 s); empty when no gait was produced."""
    solve_time_s: float
    iterations: int
    reused: bool
    """True: taken from the cache after its checksums were verified, not solved again."""
    solver_status: str
    initial_guess: str
    refitted: bool = False
    """True: a reused gait whose virtual constraints were fitted again (other fit settings)."""
    cache_issues: list[str] = field(default_factory=list)
    """Problems found with the cached files of this speed (they were rebuilt)."""
    lateral_speed_mps: float = 0.0
    step_height_m: float = 0.0
    worker: str = ""
    """``host:pid`` of the process that solved the gait (:func:`worker_id`; the manifest
    entry's, for a reused gait); empty if not recorded."""
    pair_issue: str = ""
    """Why this lateral point's stored step and its mirror point's do not join into one
    two-step gait after the pair pass (:meth:`_Build.resolve_pairs`); empty if they join or
    the point has no pair. Such a gait is stored but is not a walkable two-step gait."""

    @property
    def point(self) -> GridPoint:
        return GridPoint(self.speed_mps, self.lateral_speed_mps, self.step_height_m)

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass
class Guess:
    """An initial guess for a solve: a gait to warm-start from, or None for a cold start."""

    label: str
    gait: Gait | None


@dataclass
class _Segment:
    """Grid points of a chain still to solve, in order, and the point whose gait warm-starts
    the next of them (the chain's seed, then its last success; None: a cold start)."""

    speeds: list[GridPoint]
    warm_mps: GridPoint | None


@dataclass
class SolveOutcome:
    """A task's result: the recorded gait (None if every attempt raised) and its fit."""

    gait: Gait | None
    fit: GaitFit | None
    initial_guess: str
    reason: str
    worker: str = ""
    """``host:pid`` of the process that ran the task (:func:`worker_id`)."""


def worker_id() -> str:
    """``host:pid`` of this process: where a task ran, recorded with its gait."""
    return f"{socket.gethostname()}:{os.getpid()}"


def solve_speed(
    problem: GaitProblem,
    guesses: Sequence[Guess],
    solve: SolveFunction,
    fit_config: FitConfig,
    accepted_violation: float = ACCEPTED_DENSE_VIOLATION,
) -> SolveOutcome:
    """One task (runs in a worker): try the guesses in order until a solve succeeds, then fit.

    An exception in the solver or the fit counts as a failed attempt with its message as the
    reason; the outcome keeps the last attempt's gait.
    """
    worker = worker_id()
    outcome, tried = SolveOutcome(None, None, "", "no initial guess", worker), []
    for guess in guesses:
        label = ", then ".join([*tried, guess.label])
        tried.append(f"{guess.label} (failed)")
        try:
            gait = solve(problem, warm_start=guess.gait)
            rejection = dense_rejection(gait, accepted_violation)
            if gait.status == "solved" and rejection is None:
                fit = fit_gait(gait, fit_config)
                return SolveOutcome(gait, fit, label, gait.solver_status, worker)
            if rejection is not None:
                gait.status, gait.solver_status = "failed", f"{gait.solver_status}; {rejection}"
            outcome = SolveOutcome(gait, None, label, gait.solver_status, worker)
        except Exception as e:  # noqa: BLE001 - a crash at one speed must not end the build
            outcome = SolveOutcome(None, None, label, f"{type(e).__name__}: {e}", worker)
    return outcome


def solve_pair_steps(
    problem: GaitProblem,
    guess: Guess,
    solve_pair: PairSolveFunction,
    fit_config: FitConfig,
    accepted_violation: float = ACCEPTED_DENSE_VIOLATION,
) -> tuple[SolveOutcome, SolveOutcome] | str:
    """One task (runs in a worker): the two-step gait at ``problem``'s point from ``guess``,
    both steps accepted and fitted: ``(step A at the point, step B at its mirror point)``, or
    why not (the solve raised, or a step was not solved or not accepted)."""
    worker = worker_id()
    try:
        steps = solve_pair(problem, warm_start=guess.gait)
        outcomes = []
        for name, gait in zip("AB", steps, strict=True):
            if gait.status != "solved":
                return f"step {name} {gait.status} ({gait.solver_status})"
            rejection = dense_rejection(gait, accepted_violation)
            if rejection is not None:
                return f"step {name} not accepted: {rejection}"
            outcomes.append(SolveOutcome(gait, fit_gait(gait, fit_config), guess.label,
                                         gait.solver_status, worker))  # fmt: skip
        return outcomes[0], outcomes[1]
    except Exception as e:  # noqa: BLE001 - reported as the pair's issue, the build goes on
        return f"the two-step solve raised {type(e).__name__}: {e}"


def mirror_point(point: GridPoint) -> GridPoint:
    """The point at the opposite lateral speed."""
    return point._replace(lateral_speed_mps=-point.lateral_speed_mps + 0.0)


def pair_mismatches(gaits: dict[GridPoint, Gait], model: StepModel) -> list[GridPoint]:
    """The points at positive lateral speed whose stored right step and their mirror point's
    do not join into one two-step gait: the periodicity residual through the impact map
    (:func:`optimize.validate.validate_pair`), either way, above
    :data:`~optimize.validate.PERIODICITY_TOLERANCE`. ``gaits``: the solved gaits by point."""
    mismatched = []
    for point, gait in sorted(gaits.items()):
        mirror = mirror_point(point)
        if point.lateral_speed_mps <= 0.0 or mirror not in gaits:
            continue
        check = validate_pair(gait, gaits[mirror], model)
        if max(check["periodicity_a_to_b"], check["periodicity_b_to_a"]) > PERIODICITY_TOLERANCE:
            mismatched.append(point)
    return mismatched


def cost_outliers(results: dict, margin: float = OUTLIER_COST_MARGIN) -> list:
    """Points whose solved gait costs more than ``(1 + margin)`` times the line through the
    costs of its two solved neighbouring speeds on the same speed line: a poorer local
    optimum than theirs. ``results`` is keyed by :class:`GridPoint` (or by speed, m/s).

    >>> from types import SimpleNamespace as R
    >>> costs = {0.0: 100.0, 0.1: 104.0, 0.2: 102.0, 0.3: 103.0}
    >>> cost_outliers({v: R(status="solved", cost={"total": c}) for v, c in costs.items()})
    [0.1]
    """
    lines: dict = {}
    for point in results:
        lines.setdefault(_line(point), []).append(point)
    flagged = []
    for points in lines.values():
        points.sort(key=_speed)
        for a, v, b in zip(points, points[1:], points[2:], strict=False):
            trio = [results[x] for x in (a, v, b)]
            if any(r.status != "solved" or "total" not in r.cost for r in trio):
                continue
            ca, cv, cb = (r.cost["total"] for r in trio)
            line = ca + (cb - ca) * (_speed(v) - _speed(a)) / (_speed(b) - _speed(a))
            if cv > (1.0 + margin) * line:
                flagged.append(v)
    return flagged


def _speed(point) -> float:
    return point.speed_mps if isinstance(point, GridPoint) else float(point)


def _line(point) -> tuple[float, float]:
    return point.line if isinstance(point, GridPoint) else (0.0, 0.0)


def dense_rejection(gait: Gait, accepted: float = ACCEPTED_DENSE_VIOLATION) -> str | None:
    """Why a solved gait fails the library's dense-grid acceptance, or None if it passes."""
    violations = gait.validation.get("max_violation", {})
    if gait.status != "solved" or not violations:
        return None
    name = max(violations, key=violations.get)
    if violations[name] <= accepted:
        return None
    return f"rejected: dense-grid {name} {violations[name]:.2e} > {accepted:g}"


# --- executors ---------------------------------------------------------------------------------
class _Pool:
    """Submit tasks and wait for the first to finish (concurrent.futures semantics)."""

    def submit(self, fn, *args):
        raise NotImplementedError

    def wait_any(self, futures: list) -> set:
        done, _ = concurrent.futures.wait(futures, return_when="FIRST_COMPLETED")
        return done


class _InlinePool(_Pool):
    def submit(self, fn, *args):
        future: concurrent.futures.Future = concurrent.futures.Future()
        try:
            future.set_result(fn(*args))
        except Exception as e:  # noqa: BLE001 - re-raised by future.result() like a worker's
            future.set_exception(e)
        return future


class _ProcessPool(_Pool):
    def __init__(self, executor: concurrent.futures.ProcessPoolExecutor) -> None:
        self.executor = executor

    def submit(self, fn, *args):
        return self.executor.submit(fn, *args)


class _DaskPool(_Pool):
    def __init__(self, client) -> None:
        self.client = client

    def submit(self, fn, *args):
        return self.client.submit(fn, *args, pure=False)

    def wait_any(self, futures: list) -> set:
        from distributed import wait

        return set(wait(futures, return_when="FIRST_COMPLETED").done)


@contextmanager
def _open_pool(executor: str, workers: int, scheduler: str | None,
               scheduler_timeout_s: float = SCHEDULER_TIMEOUT_S) -> Iterator[_Pool]:  # fmt: skip
    if executor == "inline":
        yield _InlinePool()
    elif executor == "process":
        context = multiprocessing.get_context("spawn")
        pool = concurrent.futures.ProcessPoolExecutor(max_workers=workers, mp_context=context)
        try:
            yield _ProcessPool(pool)
        finally:
            pool.shutdown(wait=True, cancel_futures=True)
    else:
        from distributed import Client, LocalCluster

        try:
            if scheduler is None:
                cluster = LocalCluster(n_workers=workers, threads_per_worker=1,
                                       dashboard_address=None)  # fmt: skip
                client = Client(cluster)
            else:
                cluster, client = None, Client(scheduler, timeout=scheduler_timeout_s)
        except (OSError, TimeoutError, ValueError) as e:
            raise BuildError(f"cannot connect to the dask scheduler {scheduler}: {e}") from None
        try:
            yield _DaskPool(client)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()


@contextmanager
def build_lock(folder: Path) -> Iterator[None]:
    """Hold an exclusive ``flock`` on the cache folder itself (the OS drops it even on kill -9).

    Raises:
        BuildError: another process holds it.
    """
    descriptor = os.open(folder, os.O_RDONLY)
    try:
        try:
            fcntl.flock(descriptor, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise BuildError(f"another build is writing {folder}") from None
        yield
    finally:
        os.close(descriptor)


# --- the build ---------------------------------------------------------------------------------
def problem_at(template: GaitProblem, point: float | GridPoint) -> GaitProblem:
    """A validated copy of ``template`` at a speed (m/s) or a :class:`GridPoint`.

    Raises:
        optimize.config.ConfigError: the copy is not a valid problem.
    """
    problem = copy.deepcopy(template)
    if not isinstance(point, GridPoint):
        point = GridPoint(float(point), template.lateral_speed_mps, template.step_height_m)
    for name, value in point._asdict().items():
        setattr(problem, name, float(value))
    return problem.validate()


def solve_grid_point(problem: GaitProblem, *, warm_start: Gait | None = None) -> Gait:
    """The library's gait at ``problem``'s grid point: the one-step gait
    (:func:`optimize.solver.solve_gait`), or at a lateral speed the right step of the
    two-step gait (:func:`optimize.solver.solve_gait_pair`'s step A; the left step is the
    mirror image of the right step at the opposite lateral speed, which the library holds as
    its own point)."""
    if problem.lateral_speed_mps == 0.0:
        return solve_gait(problem, warm_start=warm_start)
    return solve_gait_pair(problem, warm_start=warm_start)[0]


class _Build:
    """State of one build: the cache, the results so far and the gaits to warm-start from."""

    def __init__(
        self,
        folder: Path,
        problems: dict[GridPoint, GaitProblem],
        solve: SolveFunction,
        fit_config: FitConfig,
        progress: Callable[[GaitResult], None] | None,
        accepted_violation: float,
        first_guess: str,
    ) -> None:
        self.folder, self.problems = folder, problems
        self.first_guess = first_guess
        self.accepted_violation = accepted_violation
        self.solve, self.fit_config, self.progress = solve, fit_config, progress
        self.speeds = sorted(problems)
        self.manifest = Manifest.load(folder)
        self.results: dict[GridPoint, GaitResult] = {}
        self.cache_issues: dict[GridPoint, list[str]] = {}
        self._gaits: dict[GridPoint, Gait] = {}

    def reuse(self, force: bool) -> None:
        """Take every cached gait that matches its problem and its checksums."""
        for speed in self.speeds:
            stem = speed.stem
            entry = self.manifest.entries.get(stem)
            if entry is None or force:
                continue
            issues = verify(entry, self.folder)
            if issues:
                self.manifest.discard(stem)  # the library must not offer a damaged gait
                self.cache_issues[speed] = issues
                continue
            if entry.problem_key == self.problems[speed].key() and entry.status == "solved":
                gait = Gait.load(self.folder / stem)
                if dense_rejection(gait, self.accepted_violation) is not None:
                    continue  # solved before the acceptance test, and fails it: solve again
                refit = entry.fit_config != asdict(self.fit_config)
                if refit:  # same gait, other fit settings: no need to solve again
                    fit = fit_gait(gait, self.fit_config)
                    entry = self.manifest.store(gait, fit, stem=stem,
                                                initial_guess=entry.initial_guess,
                                                worker=entry.worker)  # fmt: skip
                self._finish(speed, _result(entry, reused=True, refitted=refit))

    def run(self, jobs: list[list[Chain]], pool: _Pool, workers: int) -> None:
        """Run the jobs in parallel, each chain of a job in order, until all have finished.

        A worker whose job is done takes over the far end of the longest unfinished chain
        (:meth:`_steal`), so that one slow chain does not hold the build back.
        """
        queues = [[_Segment(list(c.speeds_mps), c.seed_mps) for c in job] for job in jobs]
        queues += [[] for _ in range(workers - len(queues))]
        running: dict = {}

        def start(queue: list[_Segment]) -> None:
            segment = self._next_segment(queue) or self._steal(queues, queue)
            if segment is None:
                return
            speed = segment.speeds.pop(0)
            warm = segment.warm_mps if self._solved(segment.warm_mps) else None
            args = (self.problems[speed], self._guesses(speed, warm), self.solve,
                    self.fit_config, self.accepted_violation)  # fmt: skip
            running[pool.submit(solve_speed, *args)] = (queue, segment, speed)

        for queue in queues:
            start(queue)
        while running:
            done = pool.wait_any(list(running))
            for future in [f for f in running if f in done]:  # in submission order
                queue, segment, speed = running.pop(future)
                self._record(speed, future.result())
                if self._solved(speed):
                    segment.warm_mps = speed
                start(queue)

    def resolve_outliers(self, pool: _Pool) -> None:
        """Re-solve each :func:`cost_outliers` speed warm from each of its two neighbours
        (in parallel) and keep the cheapest valid gait of the three; its ``initial_guess``
        then says :data:`OUTLIER_LABEL` and which start won. A speed re-solved before is not
        re-solved again."""
        flagged = [v for v in cost_outliers(self.results)
                   if OUTLIER_LABEL not in self.results[v].initial_guess]  # fmt: skip
        running = {}
        for speed in flagged:
            line = sorted((p for p in self.speeds if p.line == speed.line), key=_speed)
            i = line.index(speed)
            for neighbour in (line[i - 1], line[i + 1]):
                args = (self.problems[speed], [self._warm(neighbour)], self.solve,
                        self.fit_config, self.accepted_violation)  # fmt: skip
                running[pool.submit(solve_speed, *args)] = speed
        outcomes: dict[GridPoint, list[SolveOutcome]] = {v: [] for v in flagged}
        while running:
            done = pool.wait_any(list(running))
            for future in [f for f in running if f in done]:
                outcomes[running.pop(future)].append(future.result())
        for speed, tries in outcomes.items():
            current = self.results[speed]
            valid = [o for o in tries if o.gait is not None and o.fit is not None
                     and o.gait.status == "solved"]  # fmt: skip
            best = min(valid, key=lambda o: o.gait.cost["total"], default=None)
            stem = speed.stem
            if best is not None and best.gait.cost["total"] < current.cost["total"]:
                gait, fit, worker = best.gait, best.fit, best.worker
                label = f"{OUTLIER_LABEL}: {best.initial_guess} (was {current.initial_guess})"
            else:
                gait = self._gaits.get(speed) or Gait.load(self.folder / stem)
                fit = GaitFit.load(self.folder / f"{stem}_fit.npz")
                label = f"{current.initial_guess}; {OUTLIER_LABEL}, kept"
                worker = current.worker
            entry = self.manifest.store(gait, fit, stem=stem, initial_guess=label, worker=worker)
            self._gaits[speed] = gait
            self._finish(speed, _result(entry, reused=False))

    def lateral_gaits(self) -> dict[GridPoint, Gait]:
        """The solved gaits at lateral speeds other than 0, by point."""
        return {point: self._warm(point).gait for point in self.speeds
                if point.lateral_speed_mps != 0.0 and self._solved(point)}  # fmt: skip

    def resolve_pairs(self, pool: _Pool, mismatched: list[GridPoint],
                      solve_pair: PairSolveFunction) -> None:  # fmt: skip
        """Make each :func:`pair_mismatches` pair whole: solve the cheaper of its two points
        again warm from its own gait (primal-dual: it stays at its optimum), keep that step
        and store the solve's other step at the costlier point (its ``initial_guess`` then
        begins with :data:`PAIR_LABEL`). A pair whose solve fails keeps its gaits, and both
        points' results say why in ``pair_issue``; so does a re-solved pair that still does
        not join (checked again)."""
        running = {}
        for point in mismatched:
            pair = (point, mirror_point(point))
            keep, other = sorted(pair, key=lambda p: self.results[p].cost["total"])
            args = (self.problems[keep], self._warm(keep), solve_pair, self.fit_config,
                    self.accepted_violation)  # fmt: skip
            running[pool.submit(solve_pair_steps, *args)] = (keep, other)
        while running:
            done = pool.wait_any(list(running))
            for future in [f for f in running if f in done]:
                keep, other = running.pop(future)
                outcomes = future.result()
                if isinstance(outcomes, str):
                    issue = f"its steps do not join and the pair re-solve failed: {outcomes}"
                    for point in (keep, other):
                        self.results[point].pair_issue = issue
                    continue
                was = self.results[other].initial_guess
                label = {keep: f"{self.results[keep].initial_guess}; pair re-solved",
                         other: f"{PAIR_LABEL} {keep.label} (was {was})"}  # fmt: skip
                for point, outcome in zip((keep, other), outcomes, strict=True):
                    entry = self.manifest.store(outcome.gait, outcome.fit, stem=point.stem,
                                                initial_guess=label[point],
                                                worker=outcome.worker)  # fmt: skip
                    self._gaits[point] = outcome.gait
                    self._finish(point, _result(entry, reused=False))
                if pair_mismatches({p: self._gaits[p] for p in (keep, other)}, StepModel("right")):
                    for point in (keep, other):
                        self.results[point].pair_issue = "its steps do not join after the re-solve"

    def _next_segment(self, queue: list[_Segment]) -> _Segment | None:
        """The first segment of ``queue`` with a speed left to solve; speeds already done
        (reused) are dropped from its front, a solved one becoming the next warm start."""
        while queue:
            segment = queue[0]
            while segment.speeds and segment.speeds[0] in self.results:
                done = segment.speeds.pop(0)
                if self._solved(done):
                    segment.warm_mps = done
            if segment.speeds:
                return segment
            queue.pop(0)
        return None

    def _steal(self, queues: list[list[_Segment]], thief: list[_Segment]) -> _Segment | None:
        """Give ``thief`` (an idle worker's queue) the outer part of the longest segment.

        The segment must have at least :data:`MIN_STEAL_SPEEDS` speeds left; the thief takes
        the outer ``n // 2`` of its ``n``, solves the outermost first (cold, as it has no
        solved neighbour on that side) and works inward, while the owner goes on outward.
        """
        segments = [
            seg
            for queue in queues
            for seg in queue
            if len([v for v in seg.speeds if v not in self.results]) >= MIN_STEAL_SPEEDS
        ]
        if not segments:
            return None
        victim = max(segments, key=lambda seg: len(seg.speeds))
        victim.speeds = [v for v in victim.speeds if v not in self.results]
        keep = len(victim.speeds) - len(victim.speeds) // 2
        stolen = _Segment(victim.speeds[keep:][::-1], None)
        victim.speeds = victim.speeds[:keep]
        thief.append(stolen)
        return stolen

    def _guesses(self, speed: GridPoint, warm_mps: GridPoint | None) -> list[Guess]:
        if warm_mps is not None:
            guesses = [self._warm(warm_mps), Guess("cold", None)]
            return guesses if self.first_guess == "warm" else guesses[::-1]
        solved = [p for p in _grid_neighbours(self.speeds, speed) if self._solved(p)]
        solved.sort(key=lambda p: sum((a - b) ** 2 for a, b in zip(p, speed, strict=True)))
        return [Guess("cold", None)] + [self._warm(v) for v in solved[:1]]

    def _solved(self, speed: GridPoint | None) -> bool:
        result = self.results.get(speed)
        return result is not None and result.status == "solved"

    def _warm(self, speed: GridPoint) -> Guess:
        if speed not in self._gaits:
            self._gaits[speed] = Gait.load(self.folder / speed.stem)
        return Guess(f"warm from {speed.label}", self._gaits[speed])

    def _record(self, speed: GridPoint, outcome: SolveOutcome) -> None:
        stem = speed.stem
        if outcome.gait is None:
            problem = self.problems[speed]
            entry = ManifestEntry(
                speed_mps=speed.speed_mps, problem_key=problem.key(), stem=stem,
                status="failed", solver_status=outcome.reason,
                initial_guess=outcome.initial_guess, cost={}, solve_time_s=0.0, iterations=0,
                grid=problem.grid_point(), worker=outcome.worker,
            )  # fmt: skip
            self.manifest.record_failure(entry)
        else:
            entry = self.manifest.store(outcome.gait, outcome.fit, stem=stem,
                                        initial_guess=outcome.initial_guess,
                                        worker=outcome.worker)  # fmt: skip
            if entry.status == "solved":
                self._gaits[speed] = outcome.gait
        self._finish(speed, _result(entry, reused=False))

    def _finish(self, speed: GridPoint, result: GaitResult) -> None:
        result.cache_issues = self.cache_issues.get(speed, [])
        self.results[speed] = result
        if self.progress is not None:
            self.progress(result)


def _result(entry: ManifestEntry, *, reused: bool, refitted: bool = False) -> GaitResult:
    point = entry.point
    return GaitResult(
        speed_mps=entry.speed_mps, status=entry.status, cost=dict(entry.cost),
        solve_time_s=entry.solve_time_s, iterations=entry.iterations, reused=reused,
        solver_status=entry.solver_status, initial_guess=entry.initial_guess, refitted=refitted,
        lateral_speed_mps=point["lateral_speed_mps"], step_height_m=point["step_height_m"],
        worker=entry.worker,
    )  # fmt: skip


def _grid_neighbours(points: Sequence[GridPoint], point: GridPoint) -> list[GridPoint]:
    """The points next to ``point`` along each axis of the grid that ``points`` span."""
    neighbours = []
    for axis in range(len(point)):
        values = sorted({p[axis] for p in points if all(
            p[a] == point[a] for a in range(len(point)) if a != axis)})  # fmt: skip
        i = values.index(point[axis])
        for j in (i - 1, i + 1):
            if 0 <= j < len(values):
                neighbours.append(point._replace(**{point._fields[axis]: values[j]}))
    return neighbours


def build_library(
    speeds: Sequence[float],
    *,
    cache_dir: Path,
    problem_template: GaitProblem,
    force: bool = False,
    workers: int = 1,
    executor: str = "process",
    scheduler: str | None = None,
    scheduler_timeout_s: float = SCHEDULER_TIMEOUT_S,
    solve: SolveFunction = solve_grid_point,
    solve_pair: PairSolveFunction | None = None,
    fit_config: FitConfig | None = None,
    accepted_dense_violation: float = ACCEPTED_DENSE_VIOLATION,
    first_guess: str = "warm",
    progress: Callable[[GaitResult], None] | None = None,
    step_heights: Sequence[float] | None = None,
    lateral_speeds: Sequence[float] | None = None,
) -> list[GaitResult]:
    """Solve (or reuse) a gait at every grid point and keep the cache folder consistent.

    Args:
        speeds: speeds (m/s), e.g. from :func:`gaitlib.core.build_plan.parse_speeds`.
        cache_dir: the cache folder (created if missing).
        problem_template: the problem solved at every speed (its ``speed_mps`` is replaced).
        force: solve every speed again, even if the cache holds a matching gait.
        workers: parallel solves (at most the number of warm-start chains are used).
        executor: one of :data:`EXECUTORS`.
        scheduler: address of a running dask scheduler (``executor="dask"``); None starts a
            local cluster of ``workers`` processes.
        scheduler_timeout_s: how long to wait to connect to ``scheduler`` (s).
        solve: the solver, injectable (module docstring of :data:`SolveFunction`).
        solve_pair: the two-step solver of the pair pass (:meth:`_Build.resolve_pairs`);
            None: :func:`optimize.solver.solve_gait_pair` with the default ``solve``, and no
            pair pass with another one (whose gaits need not be physical).
        fit_config: how the virtual constraints are fitted.
        accepted_dense_violation: a solved gait whose worst dense-grid violation (in each
            constraint's units) exceeds this counts as a failed attempt.
        first_guess: one of :data:`FIRST_GUESSES` (module docstring).
        progress: called with each speed's :class:`GaitResult` as soon as it is recorded.
        step_heights: step heights (m) of the grid, every speed at each
            (:func:`gaitlib.core.build_plan.grid_plan`); None: the template's alone.
        lateral_speeds: lateral speeds (m/s) of the grid, at every speed and step height;
            None: the template's alone.

    Returns:
        One result per grid point, by step height then speed.

    Raises:
        ValueError: no speeds, fewer than one worker, an unknown executor or first guess.
        optimize.config.ConfigError: the template is not valid at some speed.
        BuildError: another build holds the cache, or the dask scheduler cannot be reached.
        OSError: the cache folder cannot be written.
    """
    if executor not in EXECUTORS:
        raise ValueError(f"unknown executor {executor!r}; choose one of {', '.join(EXECUTORS)}")
    if workers < 1:
        raise ValueError(f"{workers} workers: at least 1 is needed")
    if not scheduler_timeout_s > 0:
        raise ValueError(f"scheduler timeout {scheduler_timeout_s} s: it must be positive")
    if first_guess not in FIRST_GUESSES:
        raise ValueError(f"unknown first guess {first_guess!r}; choose cold or warm")
    if step_heights is None:
        step_heights = (problem_template.step_height_m,)
    if lateral_speeds is None:
        lateral_speeds = (problem_template.lateral_speed_mps,)
    plan = grid_plan(list(speeds), list(step_heights), list(lateral_speeds))
    problems = {v: problem_at(problem_template, v) for v in plan.points}
    fit_config = (fit_config or FitConfig()).validate()
    folder = Path(cache_dir)
    folder.mkdir(parents=True, exist_ok=True)
    with build_lock(folder):
        remove_temp_files(folder)
        build = _Build(folder, problems, solve, fit_config, progress, accepted_dense_violation,
                       first_guess)  # fmt: skip
        build.reuse(force)
        if len(build.results) < len(problems):
            with _open_pool(executor, workers, scheduler, scheduler_timeout_s) as pool:
                centre, *phases = plan.phases
                if first_guess == "warm":
                    build.run([list(centre)], pool, workers=1)
                elif phases:  # cold: the centre heads the first chain of the first phase
                    first = list(phases[0])
                    first[0] = Chain(None, (plan.centre, *first[0].speeds_mps))
                    phases[0] = tuple(first)
                else:
                    phases = [centre]
                for phase in phases:
                    build.run(split_jobs(phase, workers), pool, workers)
        if cost_outliers(build.results):
            with _open_pool(executor, workers, scheduler, scheduler_timeout_s) as pool:
                build.resolve_outliers(pool)
        if solve_pair is None and solve is solve_grid_point:
            solve_pair = solve_gait_pair
        lateral = build.lateral_gaits() if solve_pair is not None else {}
        mismatched = pair_mismatches(lateral, StepModel("right")) if lateral else []
        if mismatched:
            with _open_pool(executor, workers, scheduler, scheduler_timeout_s) as pool:
                build.resolve_pairs(pool, mismatched, solve_pair)
    return [build.results[v] for v in plan.points]
