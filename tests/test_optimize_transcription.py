"""Gait-optimization transcription: derivatives, impact map, mirror symmetry, records."""

from __future__ import annotations

import dataclasses
import pickle

import numpy as np
import pytest
from pydrake.autodiffutils import ExtractGradient, InitializeAutoDiff

from optimize.config import HERMITE_SIMPSON as HS  # the references' transcription
from optimize.config import ConfigError, GaitProblem, SolverConfig
from optimize.dircon import (
    LOBATTO_NODES,
    LOBATTO_PHASE_BAND,
    StepTranscription,
    interval_lengths,
    quintic_state,
)
from optimize.gait import ARRAY_FIELDS, Gait
from optimize.initial_guess import standing_guess
from optimize.nlp import ProgramNlp, num_nlp_constraints
from optimize.quaternion import position_rate, quaternion_rate
from optimize.solver import COLD_UNBANDED_FIRST, _cold_stages, primal_dual_start
from optimize.validate import DenseTrajectory, impact_map

KNOTS = 6


@pytest.fixture(scope="module")
def transcription():
    return StepTranscription(GaitProblem(collocation=HS, speed_mps=0.3, num_knots=KNOTS))


@pytest.fixture(scope="module")
def guess(transcription):
    return standing_guess(transcription)


@pytest.fixture(scope="module")
def graded():
    """A graded mesh and the lift-off pitch rate: the options the default problem leaves off."""
    return StepTranscription(
        GaitProblem(
            collocation=HS,
            speed_mps=0.3,
            num_knots=KNOTS + 1,
            refined_end_intervals=1,
            lift_off_pitch_rate=True,
        )
    )


@pytest.fixture(scope="module")
def graded_guess(graded):
    return standing_guess(graded)


def _values(tr, x, variables):
    return np.vectorize(lambda v: x[tr.prog.FindDecisionVariableIndex(v)])(variables)


def _central_differences(function, x, step=1e-6):
    columns = []
    for i in range(len(x)):
        e = np.zeros(len(x))
        e[i] = step
        columns.append((function(x + e) - function(x - e)) / (2 * step))
    return np.column_stack(columns)


@pytest.mark.parametrize("which", ["knot", "midpoint", "impact", "clearance", "interval",
                                   "graded impact", "graded interval"])  # fmt: skip
def test_constraint_gradients_match_finite_differences(transcription, guess, graded,
                                                       graded_guess, which):  # fmt: skip
    tr, guess = (graded, graded_guess) if which.startswith("graded") else (transcription, guess)
    binding, function = {
        "knot": (tr.knot_bindings[2], tr.knot_function),
        "midpoint": (tr.midpoint_bindings[2], tr.midpoint_function),
        "impact": (tr.impact_binding, tr.impact_function),
        "clearance": (tr.clearance_binding, tr.clearance_function),
        "interval": (tr.interval_bindings[2], tr.interval_task_function),
        "graded impact": (tr.impact_binding, tr.impact_function),
        "graded interval": (tr.interval_bindings[0], tr.interval_bindings[0].evaluator().Eval),
    }[which]
    x = tr.prog.GetBindingVariableValues(binding, guess)
    x = x + np.random.default_rng(0).normal(scale=1e-3, size=len(x))
    x[:4] /= np.linalg.norm(x[:4])
    gradient = ExtractGradient(function(InitializeAutoDiff(x).ravel()))
    numeric = _central_differences(function, x)
    scale = max(1.0, np.abs(numeric).max())
    np.testing.assert_allclose(gradient, numeric, atol=2e-6 * scale)


def test_graded_mesh_halves_the_end_intervals(graded, graded_guess):
    tr, T = graded, graded.problem.step_time_s
    h = T / (KNOTS - 1)  # the regular interval: one knot more than the uniform mesh's
    np.testing.assert_allclose(tr.hs, [h / 2] + [h] * (KNOTS - 2) + [h / 2])
    assert tr.times[0] == 0.0 and tr.times[-1] == T
    np.testing.assert_allclose(np.diff(tr.times), tr.hs)
    assert tr._quadrature_weights().sum() == pytest.approx(T)
    np.testing.assert_array_equal(interval_lengths(GaitProblem(collocation=HS, num_knots=KNOTS,
                                                               refined_end_intervals=0)),
                                  np.full(KNOTS - 1, 0.4 / (KNOTS - 1)))  # fmt: skip
    # the dense trajectory interpolates each interval on its own length
    gait = _gait_with(_values(tr, graded_guess, tr.vars.q), tr)
    gait.v = _values(tr, graded_guess, tr.vars.v)
    traj = DenseTrajectory(gait, tr.model)
    for k in range(tr.N):
        q = gait.q[k].copy()
        q[:4] /= np.linalg.norm(q[:4])
        np.testing.assert_allclose(traj.q(tr.times[k]), q, atol=1e-12)


def test_lift_off_pitch_rate_is_the_lifting_foots_and_held_only_in_whole_swing(
    graded, graded_guess
):
    tr, m = graded, graded.model
    x = tr.prog.GetBindingVariableValues(tr.impact_binding, graded_guess)
    q, v_post = x[: m.nq], x[m.nq + m.nv : m.nq + 2 * m.nv]
    # the stance foot's pitch rate after the impact, by finite differences of its pitch
    plant, context, _ = m.bind(q, v_post)
    kin = m.mode(m.stance, False).kin
    qdot = plant.MapVelocityToQDot(context, v_post)

    def pitch(q):
        plant.SetPositions(context, q)
        return kin.foot_pitch_rad(context, m.stance)

    rate = (pitch(q + 1e-6 * qdot) - pitch(q - 1e-6 * qdot)) / 2e-6
    assert tr.impact_function(x)[-1] == pytest.approx(rate, abs=1e-7)
    lo, hi = (b[-1] for b in (tr.impact_binding.evaluator().lower_bound(),
                              tr.impact_binding.evaluator().upper_bound()))  # fmt: skip
    assert lo == hi == 0.0
    relaxed = StepTranscription(dataclasses.replace(tr.problem, swing_foot_pitch="touchdown"))
    assert relaxed.impact_binding.evaluator().upper_bound()[-1] == np.inf  # the same rows
    assert num_nlp_constraints(relaxed.prog) == num_nlp_constraints(tr.prog)


def test_forces_between_knots_are_the_quadratic_through_knot_midpoint_and_knot(
    transcription, guess
):
    tr = transcription
    gait = _gait_with(_values(tr, guess, tr.vars.q), tr)
    rng = np.random.default_rng(2)
    gait.lam, gait.lamc = rng.normal(size=gait.lam.shape), rng.normal(size=gait.lamc.shape)
    traj = DenseTrajectory(gait, tr.model)
    for k in range(tr.N - 1):
        t0, h = gait.times_s[k], gait.times_s[k + 1] - gait.times_s[k]
        np.testing.assert_allclose(traj.forces(t0), gait.lam[k], atol=1e-12)
        np.testing.assert_allclose(traj.forces(t0 + h / 2), gait.lamc[k], atol=1e-12)
        np.testing.assert_allclose(traj.forces(t0 + h * (1 - 1e-12)), gait.lam[k + 1],
                                   atol=1e-9)  # fmt: skip
        quarter = (3 * gait.lam[k] + 6 * gait.lamc[k] - gait.lam[k + 1]) / 8
        np.testing.assert_allclose(traj.forces(t0 + h / 4), quarter, atol=1e-12)


def test_impact_map_enforces_the_new_contact_and_loses_energy(transcription, guess):
    tr = transcription
    model = tr.model
    values = _values(tr, guess, tr.vars.q[-1])
    v_minus = np.random.default_rng(1).normal(size=model.nv)
    v_plus, impulse = impact_map(model, values, v_minus, model.swing)
    plant, context, _ = model.bind(values, v_plus)
    _, J, _ = model.mode(model.swing, False).evaluate(context)
    np.testing.assert_allclose(J @ v_plus, 0.0, atol=1e-10)
    M = plant.CalcMassMatrix(context)
    assert v_plus @ M @ v_plus <= v_minus @ M @ v_minus + 1e-12
    np.testing.assert_allclose(M @ (v_plus - v_minus), J.T @ impulse, atol=1e-9)


def test_mirrored_left_stance_step_has_the_same_cost_and_residuals(transcription, guess):
    right = transcription
    left = StepTranscription(
        GaitProblem(collocation=HS, speed_mps=0.3, num_knots=KNOTS, stance="left")
    )
    coords = right.model.coords
    mirrored = np.zeros(left.prog.num_vars())
    mirror_by_name = {"q": coords.mirror_q, "qc": coords.mirror_q, "v": coords.mirror_v,
                      "vc": coords.mirror_v, "vhat": coords.mirror_v, "a": coords.mirror_v,
                      "ac": coords.mirror_v, "v_post": coords.mirror_v}  # fmt: skip
    actuator_perm = [coords.actuator_names.index(n.replace("left", "@").replace("right", "left")
                     .replace("@", "right")) for n in coords.actuator_names]  # fmt: skip
    actuator_sign = np.array([-1.0 if n.startswith(("hip_roll", "hip_yaw")) else 1.0
                              for n in coords.actuator_names])  # fmt: skip
    force_sign = np.array([1, -1, 1, -1, 1, 1, 1])  # y components flip; rods swap
    for name, variables in vars(right.vars).items():
        if variables.size == 0:  # a group of the other collocation
            continue
        values = (
            right.prog.GetSolution(variables, guess)
            if False
            else np.vectorize(lambda v: guess[right.prog.FindDecisionVariableIndex(v)])(variables)
        )
        if name in mirror_by_name:
            values = np.apply_along_axis(mirror_by_name[name], -1, values)
        elif name in ("u", "uc"):
            values = values[..., actuator_perm] * actuator_sign
        elif name in ("lam", "lamc", "gam", "impulse", "p_stance"):
            sign = force_sign[: values.shape[-1]]
            values = values * sign
            if values.shape[-1] == 7:
                values = values[..., [0, 1, 2, 3, 4, 6, 5]]
        left.prog.SetDecisionVariableValueInVector(getattr(left.vars, name), values, mirrored)
    right_cost, left_cost = right.cost_terms(guess), left.cost_terms(mirrored)
    for term in ("torque", "posture"):
        assert left_cost[term] == pytest.approx(right_cost[term], rel=1e-9)
    # Residuals mirror too, up to the model's own asymmetry (Agility's pelvis CoM is 0.35 mm
    # off the mid-plane): 2e-3 in the scaled dynamics rows is 0.2 N.
    nv = right.model.nv
    for a, b in zip(right.knot_bindings, left.knot_bindings, strict=True):
        ra, rb = right.prog.EvalBinding(a, guess), left.prog.EvalBinding(b, mirrored)
        np.testing.assert_allclose(rb[:nv], coords.mirror_v(ra[:nv]), atol=2e-3)
        np.testing.assert_allclose(np.sort(np.abs(rb[nv:])), np.sort(np.abs(ra[nv:])), atol=2e-3)


def _gait_with(q, tr):
    n, nv = len(q), tr.model.nv
    zeros = np.zeros
    return Gait(problem=tr.problem, status="failed", solver="ipopt", solver_status="test",
                iterations=0, solve_time_s=0.0, dynamics_time_s=0.0,
                cost={"total": 1.0, "torque": 1.0, "posture": 0.0}, times_s=tr.times,
                q=q, v=zeros((n, nv)), a=zeros((n, nv)), u=zeros((n, 10)), lam=zeros((n, 7)),
                qc=q[:-1], vc=zeros((n - 1, nv)), ac=zeros((n - 1, nv)), lamc=zeros((n - 1, 7)),
                gam=zeros((n - 1, 7)), v_post=zeros(nv), impulse=zeros(7),
                validation={"max_violation": {"a": 1e-3}})  # fmt: skip


def test_gait_files_load_back_identically(transcription, guess, tmp_path):
    tr = transcription
    gait = _gait_with(_values(tr, guess, tr.vars.q), tr)
    gait.save(tmp_path / "g")
    again = Gait.load(tmp_path / "g")
    assert again.problem == gait.problem and again.cost == gait.cost
    assert again.validation == gait.validation
    np.testing.assert_array_equal(again.q, gait.q)
    with pytest.raises(ValueError):
        (tmp_path / "bad.yaml").write_text("- not a gait\n")
        Gait.load(tmp_path / "bad")


def _with_multipliers(gait, tr, x):
    gait.status, gait.decision = "solved", x.copy()
    gait.mult_g = np.linspace(-1.0, 1.0, num_nlp_constraints(tr.prog))
    gait.mult_x_L, gait.mult_x_U = np.full(len(x), 0.5), np.full(len(x), 0.25)
    return gait


def test_solver_arrays_load_back_and_older_files_have_none(transcription, guess, tmp_path):
    tr = transcription
    gait = _with_multipliers(_gait_with(_values(tr, guess, tr.vars.q), tr), tr, guess)
    gait.initial_guess = "warm-primal-dual"
    gait.save(tmp_path / "g")
    again = Gait.load(tmp_path / "g")
    assert again.initial_guess == "warm-primal-dual"
    for name in ("decision", "mult_g", "mult_x_L", "mult_x_U"):
        np.testing.assert_array_equal(getattr(again, name), getattr(gait, name))
    sent = pickle.loads(pickle.dumps(gait))  # what a worker process receives or returns
    for got, want in zip(sent.multipliers, gait.multipliers, strict=True):
        np.testing.assert_array_equal(got, want)
    with np.load(tmp_path / "g.npz") as arrays:  # a file written before the solver arrays
        old = {name: arrays[name] for name in ARRAY_FIELDS}
    np.savez(tmp_path / "old.npz", **old)
    text = (tmp_path / "g.yaml").read_text()
    assert "  collocation: hermite_simpson\n" in text
    (tmp_path / "old.yaml").write_text(
        text.replace("initial_guess: warm-primal-dual\n", "").replace(
            "  collocation: hermite_simpson\n", ""
        )
    )
    old_gait = Gait.load(tmp_path / "old")
    # a file from before the collocation choice is Hermite-Simpson's, whatever the default
    assert old_gait.problem.collocation == "hermite_simpson"
    assert old_gait.problem.key() == gait.problem.key()
    assert old_gait.multipliers is None and old_gait.decision.shape == (0,)
    assert old_gait.initial_guess == ""
    assert primal_dual_start(tr, old_gait) is None


def test_primal_dual_start_needs_a_solved_ipopt_gait_of_the_same_transcription(
    transcription, guess
):
    tr = transcription
    gait = _with_multipliers(_gait_with(_values(tr, guess, tr.vars.q), tr), tr, guess)
    x, (mult_g, mult_x_L, mult_x_U) = primal_dual_start(tr, gait)
    np.testing.assert_array_equal(x, guess)
    np.testing.assert_array_equal(mult_g, gait.mult_g)
    np.testing.assert_array_equal(mult_x_U, gait.mult_x_U)
    other_speed = dataclasses.replace(
        gait, problem=GaitProblem(collocation=HS, speed_mps=0.4, num_knots=KNOTS)
    )
    assert primal_dual_start(tr, other_speed) is not None  # the speed is only a bound
    for change in [{"status": "failed"}, {"solver": "snopt"}, {"mult_g": gait.mult_g[:-1]},
                   {"decision": guess[:-1]},
                   {"problem": GaitProblem(collocation=HS,
                                           speed_mps=0.3, num_knots=KNOTS, stance="left")},
                   {"problem": GaitProblem(collocation=HS, speed_mps=0.3, num_knots=KNOTS + 1)},
                   {"problem": GaitProblem(collocation=HS, speed_mps=0.3, num_knots=KNOTS,
                                           refined_end_intervals=1)}]:  # fmt: skip
        assert primal_dual_start(tr, dataclasses.replace(gait, **change)) is None, change
    tr.problem.solver.primal_dual_warm_start = False
    try:
        assert primal_dual_start(tr, gait) is None
    finally:
        tr.problem.solver.primal_dual_warm_start = True


@pytest.mark.parametrize(
    "change, message",
    [({"speed_mps": 2.5}, "speed 2.5 m/s"), ({"num_knots": 4}, "4 knots"),
     ({"stance": "middle"}, "stance"), ({"swing_foot_pitch": "mid"}, "swing foot pitch 'mid'"),
     ({"num_knots": 7, "refined_end_intervals": 4}, "4 refined end intervals"),
     ({"refined_end_intervals": -1}, "-1 refined end intervals"),
     ({"solver": SolverConfig(cold_start="guess")}, "cold start 'guess'"),
     ({"solver": SolverConfig(hessian="bfgs")}, "Hessian 'bfgs'"),
     ({"collocation": "gauss"}, "collocation 'gauss'"),
     ({"collocation": "lobatto", "num_knots": 12}, "12 knots: Lobatto collocation needs an odd")],
)  # fmt: skip
def test_bad_problems_are_refused(change, message):
    with pytest.raises(ConfigError, match=message):
        GaitProblem(**change).validate()


def test_problem_key_changes_with_every_setting():
    base = GaitProblem()
    assert GaitProblem().key() == base.key()
    assert GaitProblem(num_knots=17).key() != base.key()
    assert GaitProblem(friction_coefficient=0.5).key() != base.key()
    assert GaitProblem(refined_end_intervals=1).key() != base.key()
    assert GaitProblem(lift_off_pitch_rate=False).key() != base.key()
    assert GaitProblem(swing_pitch_rate=True).key() != base.key()
    assert GaitProblem(foot_distance_margin_m=0.0).key() != base.key()
    assert (
        GaitProblem(collocation="lobatto", num_knots=11).key()
        != GaitProblem(collocation=HS, num_knots=11).key()
    )
    assert GaitProblem(collocation="lobatto").key() == base.key()  # the default
    warm = GaitProblem()
    warm.solver.warm_start_mu_init = 1e-3  # shapes only where a warm solve starts
    warm.solver.warm_start_max_iterations = 50  # and when a warm start is given up
    assert warm.key() == base.key()
    path = GaitProblem(solver=SolverConfig(cold_start="standing", compiled=True))
    assert path.key() == base.key()  # how a cold solve starts, not what it solves


def test_every_evaluator_matches_its_bounds(transcription, guess):
    tr = transcription
    for binding in [*tr.knot_bindings, *tr.midpoint_bindings, tr.impact_binding,
                    tr.clearance_binding, *tr.interval_bindings]:  # fmt: skip
        values = tr.prog.EvalBinding(binding, guess)
        assert values.shape == binding.evaluator().lower_bound().shape


def test_foot_distance_margin_bounds_every_collocation_point():
    """Knots, midpoints and interval phases keep the paper's 0.2 m plus the margin."""
    p = GaitProblem(
        collocation=HS, num_knots=7, refined_end_intervals=1, foot_distance_margin_m=1e-3
    )
    tr = StepTranscription(p)
    floor = p.min_foot_distance_m + 1e-3
    n_eq = tr.model.nv + 3 * 7 + 1
    for k in range(tr.N):
        assert tr._knot_bounds(k)[0][n_eq + 2] == floor
    for binding in tr.interval_bindings:
        assert np.all(binding.evaluator().lower_bound()[2::4] == floor)
    for binding in tr.midpoint_bindings:
        assert binding.evaluator().lower_bound()[2 * tr.model.nv + 2] == floor
    with pytest.raises(ConfigError, match="margin"):
        GaitProblem(foot_distance_margin_m=-1e-4).validate()


def test_swing_pitch_rate_is_the_swing_foots_and_held_inside_the_swing():
    """With ``swing_pitch_rate`` the knot's last row is the swing foot's pitch rate
    (finite differences of its pitch along qdot), held at 0 at interior knots only."""
    tr = StepTranscription(GaitProblem(collocation=HS, num_knots=7, refined_end_intervals=1,
                                       swing_pitch_rate=True))  # fmt: skip
    m, rng = tr.model, np.random.default_rng(3)
    q = tr.model.plant.GetPositions(tr.model.plant.CreateDefaultContext())
    q = q + 0.05 * rng.standard_normal(len(q))
    q[:4] /= np.linalg.norm(q[:4])
    v = rng.standard_normal(m.nv)
    x = np.concatenate([q, v, np.zeros(m.nv + m.nu + 7 + 5)])
    rate = tr.knot_function(x)[-1]
    qdot = position_rate(q, v)

    def pitch(q):
        _, context, _ = m.bind(q, np.zeros(m.nv))
        return tr._swing_foot_pitch(context, False)

    assert rate == pytest.approx((pitch(q + 1e-6 * qdot) - pitch(q - 1e-6 * qdot)) / 2e-6,
                                 rel=1e-5, abs=1e-8)  # fmt: skip
    bounds = [tr._knot_bounds(k) for k in range(tr.N)]
    assert [(lo[-1], hi[-1]) for lo, hi in bounds[1:-1]] == [(0.0, 0.0)] * (tr.N - 2)
    for lo, hi in (bounds[0], bounds[-1]):
        assert (lo[-1], hi[-1]) == (-np.inf, np.inf)


def _random_state(rng, nq=19, nv=18):
    q = rng.uniform(-1.0, 1.0, nq)
    q[:4] /= np.linalg.norm(q[:4])
    return q, rng.uniform(-1.0, 1.0, nv), rng.uniform(-5.0, 5.0, nv)


def test_lobatto_quintic_passes_through_its_knots_with_their_rates():
    """The quintic of an interval (SI, h = 30 ms) is each knot's (q, v, a) at its ends, and its
    v and a are its q's and v's rates (central differences in time, step 1e-6 s; the
    quaternion's through ``quaternion_rate``), to 1e-6 of the largest value."""
    rng = np.random.default_rng(4)
    (q0, v0, a0), (q1, v1, a1) = _random_state(rng), _random_state(rng)
    q1[:4] = q0[:4] + 0.01 * q1[:4]  # a nearby orientation, as on a short interval
    q1[:4] /= np.linalg.norm(q1[:4])
    h = 0.03
    for s, knot in ((0.0, (q0, v0, a0)), (1.0, (q1, v1, a1))):
        for got, want in zip(quintic_state(q0, v0, a0, q1, v1, a1, h, s), knot, strict=True):
            np.testing.assert_allclose(got, want, rtol=0, atol=1e-9)
    step = 1e-6
    for s in (0.2, *LOBATTO_NODES, 0.9):
        q, v, a = quintic_state(q0, v0, a0, q1, v1, a1, h, s)
        plus, minus = (quintic_state(q0, v0, a0, q1, v1, a1, h, s + d / h) for d in (step, -step))
        q_rate = (plus[0] - minus[0]) / (2 * step)
        np.testing.assert_allclose(q_rate[4:], v[3:], rtol=0, atol=1e-6 * np.abs(v).max())
        np.testing.assert_allclose(q_rate[:4], quaternion_rate(q[:4], v[:3]), rtol=0,
                                   atol=1e-6 * np.abs(v).max())  # fmt: skip
        np.testing.assert_allclose((plus[1] - minus[1]) / (2 * step), a, rtol=0,
                                   atol=1e-6 * np.abs(a).max())  # fmt: skip
        assert np.linalg.norm(q[:4]) == pytest.approx(1.0, abs=1e-12)


def test_lobatto_task_configurations_lie_on_their_quintics():
    """``task_configurations`` of any knot values (random here) satisfies every constraint
    that ties the task configurations to the quintic (its linear rows and the quaternion
    rows) to 1e-12; so every guess starts feasible in them. Seven per interval."""
    tr = StepTranscription(GaitProblem(speed_mps=0.3, num_knots=7, collocation="lobatto"))
    V, prog = tr.vars, tr.prog
    rng = np.random.default_rng(7)
    x = rng.uniform(-1.0, 1.0, prog.num_vars())
    q = x[prog.FindDecisionVariableIndices(V.q.ravel())].reshape(V.q.shape)
    q[:, :4] /= np.linalg.norm(q[:, :4], axis=1, keepdims=True)
    v = x[prog.FindDecisionVariableIndices(V.v.ravel())].reshape(V.v.shape)
    a = tr.to_physical("a", x[prog.FindDecisionVariableIndices(V.a.ravel())].reshape(V.a.shape))
    prog.SetDecisionVariableValueInVector(V.q, q, x)
    prog.SetDecisionVariableValueInVector(V.qp, tr.task_configurations(q, v, a), x)
    assert V.qp.shape == (7 * (tr.N - 1), tr.model.nq)
    phase_vars = {int(i) for i in prog.FindDecisionVariableIndices(V.qp.ravel())}
    checked = 0
    for binding in prog.GetAllConstraints():
        index = prog.FindDecisionVariableIndices(binding.variables())
        e = binding.evaluator()
        if not phase_vars & set(index) or np.isinf(e.lower_bound()).any():
            continue
        if not np.array_equal(e.lower_bound(), e.upper_bound()):
            continue  # the task rows' and the speed limits' inequalities
        np.testing.assert_allclose(e.Eval(x[index]), e.lower_bound(), rtol=0, atol=1e-12)
        checked += 1
    assert checked == 2 * len(V.qp)


def test_a_cold_lobatto_solve_first_leaves_only_the_phase_bands_free():
    """The relaxations of a cold Lobatto solve: with ``cold_start: standing`` the same program
    (rows, variables) with only the phase rows' pitch and stance-point bounds opened, from
    +-LOBATTO_PHASE_BAND to infinite, so that its multipliers start the banded solve; with
    ``touchdown_first`` the touchdown-only reading before it. None under Hermite-Simpson from
    standing."""
    problem = GaitProblem(speed_mps=0.3, num_knots=7, collocation="lobatto",
                          solver=SolverConfig(cold_start="standing"))  # fmt: skip
    (stage,) = _cold_stages(problem)
    relaxed = stage.transcription
    assert "cold, " + stage.label == COLD_UNBANDED_FIRST and not relaxed.phase_bands
    banded = StepTranscription(problem)
    a, b = ProgramNlp(banded.prog), ProgramNlp(relaxed.prog)
    assert a.num_constraints == b.num_constraints
    assert banded.prog.num_vars() == relaxed.prog.num_vars()
    differ = np.flatnonzero((a.constraint_lower != b.constraint_lower)
                            | (a.constraint_upper != b.constraint_upper))  # fmt: skip
    assert len(differ) == len(banded.vars.qp) * 6  # the pitch and five stance-point rows
    np.testing.assert_array_equal(a.constraint_upper[differ], LOBATTO_PHASE_BAND)
    np.testing.assert_array_equal(a.constraint_lower[differ], -LOBATTO_PHASE_BAND)
    assert np.isinf(b.constraint_upper[differ]).all() and np.isinf(b.constraint_lower[differ]).all()
    touchdown = dataclasses.replace(problem, solver=SolverConfig(cold_start="touchdown_first"))
    first, second = _cold_stages(touchdown)
    assert first.transcription.problem.swing_foot_pitch == "touchdown"
    assert not first.transcription.phase_bands and second.label == stage.label
    assert _cold_stages(dataclasses.replace(problem, collocation="hermite_simpson",
                                            num_knots=6)) == []  # fmt: skip


def test_lobatto_torques_and_forces_pass_through_the_node_values():
    """Between knots a Lobatto gait's torques and forces are the cubics through the knot, the
    two nodes and the knot (its dense trajectory, :class:`DenseTrajectory`)."""
    tr = StepTranscription(GaitProblem(speed_mps=0.3, num_knots=7, collocation="lobatto"))
    x = standing_guess(tr)
    V = tr.vars
    rng = np.random.default_rng(2)
    uc = rng.uniform(-0.5, 0.5, V.uc.shape)
    tr.prog.SetDecisionVariableValueInVector(V.uc, uc, x)
    assert len(tr.node_times) == 2 * (tr.N - 1) == len(V.uc) == len(V.lamc)
    assert len(V.gam) == len(V.vhat) == 0
    gait = Gait(problem=tr.problem, status="solved", solver="ipopt", solver_status="",
                iterations=0, solve_time_s=0.0, dynamics_time_s=0.0, cost={},
                times_s=tr.times.copy(),
                **{name: tr.to_physical(name, x[tr.prog.FindDecisionVariableIndices(
                    getattr(V, name).ravel())].reshape(getattr(V, name).shape))
                   for name in Gait.trajectory_fields()})  # fmt: skip
    traj = DenseTrajectory(gait, tr.model)
    for n, t in enumerate(tr.node_times):
        np.testing.assert_allclose(traj.torques(t), gait.uc[n], rtol=0, atol=1e-9)
        np.testing.assert_allclose(traj.forces(t), gait.lamc[n], rtol=0, atol=1e-9)
    for k, t in enumerate(tr.times):
        np.testing.assert_allclose(traj.torques(t), gait.u[k], rtol=0, atol=1e-9)
        np.testing.assert_allclose(traj.q(t), gait.q[k], rtol=0, atol=1e-9)
    assert tr._quadrature_weights().sum() == pytest.approx(tr.problem.step_time_s)
