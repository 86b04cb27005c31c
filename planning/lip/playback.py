"""Kinematic playback of a :class:`~planning.lip.plan.LipPlan` on the full Cassie model.

Kinematic only: joint angles come from inverse kinematics at every sample; nothing is
simulated. Model: the fixed-spring plant (springs welded at rest, achilles rods closed by
constraint). World frame, metres, radians.

At each sample, Drake ``InverseKinematics`` (SNOPT, joint limits on) solves for ``q`` with:

* the whole-robot centre of mass at the LIP CoM (the LIP point mass is the robot's CoM, at
  height ``zc`` above the stance ground as the plan gives it);
* the pelvis upright (roll = pitch = 0) with the plan's heading: the mean of the stance- and
  swing-foot yaws (continuous across touch-downs, where the two swap);
* each foot's *sole midpoint* (midpoint of its front and rear toe contact points) at its
  target, the stance footstep or the swing trajectory point, and the sole line (rear to front
  toe point) level and along the foot's yaw. A Cassie leg has five degrees of freedom, so the
  foot's roll about its sole line is left to the leg: five constraints per foot;
* both achilles rods closed (``AddPointToPointDistanceConstraint``, as the standing pose).

That is 18 constraints on 18 degrees of freedom; a small quadratic cost towards the previous
sample's solution (also the initial guess) picks the branch. Samples are uniform within each
support phase, both ends included, so each phase can be differentiated on its own; a boundary
pose is the same seen from either phase (both feet on their footsteps, the CoM and heading
continuous).
"""

from __future__ import annotations

import math
from dataclasses import astuple, dataclass

import numpy as np
from numpy.typing import NDArray
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.inverse_kinematics import ComPositionConstraint, InverseKinematics
from pydrake.multibody.plant import MultibodyPlant
from pydrake.solvers import SnoptSolver, SolverOptions

from cassie_model.coordinates import CassieCoordinates
from cassie_model.kinematics import CassieKinematics
from cassie_model.parameters import (
    SIDES,
    SOLE_LENGTH_M,
    TOE_CONTACT_POINTS_M,
)
from cassie_model.standing import add_rod_closure, solve_standing_pose
from planning.lip.footsteps import Side
from planning.lip.plan import LipPlan, LipSample
from planning.lip.swing import wrap_angle_rad

SOLE_MIDPOINT_TOE_M = np.mean(list(TOE_CONTACT_POINTS_M.values()), axis=0)
"""Sole midpoint in the ``toe_<side>`` frame (m): the point placed on a footstep."""


class PlaybackError(RuntimeError):
    """Inverse kinematics found no pose for a sample of the plan (message names the time)."""


@dataclass(frozen=True)
class PlaybackConfig:
    """Settings of the kinematic playback.

    Attributes:
        sample_rate_hz: Target IK sample rate (Hz); each phase gets
            ``ceil(duration * rate)`` uniform intervals.
        feasibility_tolerance: SNOPT major feasibility tolerance (constraint units: m, rad).
        acceptance_tolerance: A solution is accepted when every constraint holds to this
            (m, rad), also when SNOPT stops short of ``feasibility_tolerance`` (it may report
            that the point cannot be improved).
        attempts: SNOPT runs per sample, each restarted from where the last one stopped.
        regularization_weight: Weight of ``|q - q_previous|^2`` (1/rad^2, 1/m^2).
    """

    sample_rate_hz: float = 200.0
    feasibility_tolerance: float = 1e-10
    acceptance_tolerance: float = 1e-8
    attempts: int = 3
    regularization_weight: float = 1e-3

    def __post_init__(self) -> None:
        if not self.sample_rate_hz > 0.0:
            raise ValueError(f"sample_rate_hz must be positive, got {self.sample_rate_hz}")


@dataclass(frozen=True)
class PoseTargets:
    """What one IK sample must achieve (world frame).

    Attributes:
        com_m: Whole-robot CoM (x, y, z), metres.
        pelvis_yaw_rad: Pelvis heading, radians (roll and pitch are zero).
        sole_midpoint_m: Sole-midpoint target of each foot, metres.
        foot_yaw_rad: Sole-line yaw of each foot, radians.
    """

    com_m: NDArray[np.float64]
    pelvis_yaw_rad: float
    sole_midpoint_m: dict[Side, NDArray[np.float64]]
    foot_yaw_rad: dict[Side, float]

    @classmethod
    def from_sample(cls, sample: LipSample) -> PoseTargets:
        """Targets of a plan sample: CoM, both feet, heading midway between the feet's yaws."""
        stance, swing = sample.stance_side, sample.swing_side
        half_turn = 0.5 * wrap_angle_rad(sample.swing_yaw_rad - sample.stance_yaw_rad)
        return cls(
            com_m=np.asarray(sample.com_position_m, dtype=float),
            pelvis_yaw_rad=sample.stance_yaw_rad + half_turn,
            sole_midpoint_m={stance: sample.stance_foot_m, swing: sample.swing_foot_m},
            foot_yaw_rad={stance: sample.stance_yaw_rad, swing: sample.swing_yaw_rad},
        )

    def toe_points_m(self, side: Side) -> NDArray[np.float64]:
        """Target front and rear toe-point positions (3 x 2, columns), metres."""
        yaw = self.foot_yaw_rad[side]
        half = 0.5 * SOLE_LENGTH_M * np.array([math.cos(yaw), math.sin(yaw), 0.0])
        middle = self.sole_midpoint_m[side]
        return np.column_stack([middle + half, middle - half])


@dataclass(frozen=True)
class IkResiduals:
    """Worst constraint errors over the played-back motion, measured after the solve.

    Attributes:
        foot_position_max_m: Largest toe-point distance from its target (both feet), metres.
        rod_closure_max_m: Largest achilles-rod length error, metres.
        com_max_m: Largest CoM distance from the LIP CoM, metres.
        pelvis_orientation_max_rad: Largest pelvis rotation angle away from upright at the
            heading, radians.
        joint_limit_violation_max_rad: Largest excursion beyond a joint limit (0 inside),
            radians.
    """

    foot_position_max_m: float
    rod_closure_max_m: float
    com_max_m: float
    pelvis_orientation_max_rad: float
    joint_limit_violation_max_rad: float

    @staticmethod
    def worst(rows: list[IkResiduals]) -> IkResiduals:
        """Field-wise maximum of a list of residuals."""
        return IkResiduals(*np.max([astuple(row) for row in rows], axis=0).tolist())


@dataclass(frozen=True)
class PhasePlayback:
    """IK solution over one support phase.

    Attributes:
        phase_index: Support phase ``n``.
        stance_side: Side of the stance foot.
        times_s: Uniform sample times from the phase start to its end, seconds.
        q: Generalized positions of the fixed-spring model, one row per sample.
    """

    phase_index: int
    stance_side: Side
    times_s: NDArray[np.float64]
    q: NDArray[np.float64]


@dataclass(frozen=True)
class Playback:
    """The played-back motion.

    Attributes:
        sample_rate_hz: Actual sample rate (Hz): intervals per phase over the phase duration.
        phases: One entry per support phase; consecutive phases share their boundary pose.
        residuals: Worst IK errors over all samples.
    """

    sample_rate_hz: float
    phases: tuple[PhasePlayback, ...]
    residuals: IkResiduals

    def motion(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Return times (n,) s and positions (n, nq) with each shared boundary pose once."""
        times = [self.phases[0].times_s[:1]] + [phase.times_s[1:] for phase in self.phases]
        q = [self.phases[0].q[:1]] + [phase.q[1:] for phase in self.phases]
        return np.concatenate(times), np.vstack(q)


class FullModelIk:
    """Inverse kinematics of the fixed-spring Cassie for :class:`PoseTargets`.

    Args:
        plant: A finalized fixed-variant plant.
        config: Solver settings.
    """

    def __init__(self, plant: MultibodyPlant, config: PlaybackConfig) -> None:
        self.plant = plant
        self.config = config
        self.coords = CassieCoordinates(plant)
        self.kin = CassieKinematics(plant)
        self._context = plant.CreateDefaultContext()
        self._solver = SnoptSolver()
        self._options = SolverOptions()
        for name in ("Major feasibility tolerance", "Minor feasibility tolerance"):
            self._options.SetOption(self._solver.id(), name, config.feasibility_tolerance)
        self._quaternion = [self.coords.q_index(f"pelvis_q{c}") for c in "wxyz"]
        self._lower = plant.GetPositionLowerLimits()
        self._upper = plant.GetPositionUpperLimits()

    def solve(self, targets: PoseTargets, q_guess: NDArray[np.float64]) -> NDArray[np.float64]:
        """Return ``q`` meeting ``targets``, starting from (and regularized towards) ``q_guess``.

        Raises:
            PlaybackError: If a constraint is violated by more than the acceptance tolerance.
        """
        plant = self.plant
        ik = InverseKinematics(plant, with_joint_limits=True)
        prog, q = ik.prog(), ik.q()
        world = plant.world_frame()
        yaw = targets.pelvis_yaw_rad
        qw, qx, qy, qz = q[self._quaternion]
        prog.AddBoundingBoxConstraint(0.0, 0.0, [qx, qy])
        prog.AddLinearEqualityConstraint(math.sin(yaw / 2) * qw - math.cos(yaw / 2) * qz, 0.0)
        com = prog.NewContinuousVariables(3, "com")
        prog.AddConstraint(
            ComPositionConstraint(plant, None, world, ik.context()), np.concatenate([q, com])
        )
        prog.AddBoundingBoxConstraint(targets.com_m, targets.com_m, com)
        front = TOE_CONTACT_POINTS_M["toe_front"]
        for side in SIDES:
            toe = plant.GetFrameByName(f"toe_{side}")
            X_WA = RigidTransform(
                RotationMatrix.MakeZRotation(targets.foot_yaw_rad[side]),
                targets.sole_midpoint_m[side],
            )
            ik.AddPositionConstraint(
                toe, SOLE_MIDPOINT_TOE_M, world, X_WA, np.zeros(3), np.zeros(3)
            )
            ik.AddPositionConstraint(toe, front, world, X_WA, [0.0, 0.0, 0.0], [np.inf, 0.0, 0.0])
            add_rod_closure(ik, plant, side)
        weight = self.config.regularization_weight
        prog.AddQuadraticErrorCost(weight * np.eye(len(q)), q_guess, q)
        prog.SetInitialGuess(q, q_guess)
        prog.SetInitialGuess(com, targets.com_m)
        for _ in range(self.config.attempts):
            result = self._solver.Solve(prog, None, self._options)
            violated = result.GetInfeasibleConstraintNames(prog, self.config.acceptance_tolerance)
            if not violated:
                break
            prog.SetInitialGuessForAllVariables(result.GetSolution())
        else:
            raise PlaybackError(
                f"inverse kinematics stopped with {result.get_solution_result().name}, "
                f"{len(violated)} constraints violated"
            )
        q_solution = result.GetSolution(q)
        q_solution[self._quaternion] /= np.linalg.norm(q_solution[self._quaternion])
        return q_solution

    def residuals(self, q: NDArray[np.float64], targets: PoseTargets) -> IkResiduals:
        """Measure how well ``q`` meets ``targets`` (independently of the IK constraints)."""
        context = self._context
        self.plant.SetPositions(context, q)
        feet = max(
            float(
                np.linalg.norm(
                    self.kin.contact_points_W(context, side) - targets.toe_points_m(side), axis=0
                ).max()
            )
            for side in SIDES
        )
        R_WP = self.plant.CalcRelativeRotationMatrix(context, self.kin.world, self.kin.pelvis)
        pelvis = RotationMatrix.MakeZRotation(targets.pelvis_yaw_rad).InvertAndCompose(R_WP)
        beyond = np.maximum(self._lower - q, q - self._upper)
        return IkResiduals(
            foot_position_max_m=feet,
            rod_closure_max_m=float(np.abs(self.kin.rod_closure_residual_m(context)).max()),
            com_max_m=float(np.linalg.norm(self.kin.center_of_mass_W(context) - targets.com_m)),
            pelvis_orientation_max_rad=float(pelvis.ToAngleAxis().angle()),
            joint_limit_violation_max_rad=max(float(beyond.max()), 0.0),
        )


def phase_times_s(plan: LipPlan, phase_index: int, sample_rate_hz: float) -> NDArray[np.float64]:
    """Uniform sample times of one support phase, both ends included, seconds."""
    phase = plan.phases[phase_index]
    intervals = max(math.ceil(phase.duration_s * sample_rate_hz - 1e-9), 1)
    return np.linspace(phase.start_time_s, phase.end_time_s, intervals + 1)


def play_back(
    plan: LipPlan, *, plant: MultibodyPlant, config: PlaybackConfig | None = None
) -> Playback:
    """Solve the full-model IK over the whole plan, each sample warm-started from the last.

    The first sample starts from the standing pose (knee -1.2 rad) turned to the first
    heading and shifted under the first CoM target.

    Args:
        plan: The LIP plan.
        plant: A finalized fixed-variant plant.
        config: Playback settings (defaults: 200 Hz).

    Raises:
        PlaybackError: At the first sample IK cannot solve (time and phase in the message).
    """
    config = config if config is not None else PlaybackConfig()
    ik = FullModelIk(plant, config)
    q_guess = _initial_guess(plan, plant, ik.coords)
    phases, residuals = [], []
    for phase in plan.phases:
        times = phase_times_s(plan, phase.index, config.sample_rate_hz)
        rows = []
        for time_s in times:
            targets = PoseTargets.from_sample(plan.sample(float(time_s)))
            try:
                q_guess = ik.solve(targets, q_guess)
            except PlaybackError as error:
                raise PlaybackError(
                    f"no full-model pose at t = {time_s:.4f} s (phase {phase.index}): {error}"
                ) from None
            rows.append(q_guess)
            residuals.append(ik.residuals(q_guess, targets))
        stance = plan.footsteps[phase.index].side
        phases.append(PhasePlayback(phase.index, stance, times, np.array(rows)))
    intervals = len(phases[0].times_s) - 1
    return Playback(
        sample_rate_hz=intervals / plan.phases[0].duration_s,
        phases=tuple(phases),
        residuals=IkResiduals.worst(residuals),
    )


def _initial_guess(
    plan: LipPlan, plant: MultibodyPlant, coords: CassieCoordinates
) -> NDArray[np.float64]:
    q = solve_standing_pose(knee_rad=-1.2, plant=plant).q.copy()
    first = PoseTargets.from_sample(plan.sample(0.0))
    yaw = first.pelvis_yaw_rad
    q[[coords.q_index(f"pelvis_q{c}") for c in "wxyz"]] = [
        math.cos(yaw / 2),
        0.0,
        0.0,
        math.sin(yaw / 2),
    ]
    base = [coords.q_index(f"pelvis_{c}") for c in "xyz"]
    q[base[:2]] = first.com_m[:2]
    return q
