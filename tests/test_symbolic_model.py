"""The CasADi model of Cassie (:mod:`cassie_model.symbolic`) against Drake's float plant.

:class:`~cassie_model.symbolic.SymbolicCassie` rewrites the fixed-spring Drake plant's tree
(frames, axes, inertias, damping, reflected rotor inertia, gravity) as CasADi expressions so
that the trajectory optimizer can get exact first and second derivatives. Drake stays the
reference: at five random states (fixed seeds; a random unit quaternion, pelvis position in
[-1, 1]^3 m, joint angles uniform in [-1, 1] rad, normal random ``v`` and ``a``) these tests
check that the symbolic expressions reproduce:

* the inverse dynamics (``CalcInverseDynamics`` with the force elements' contribution, i.e.
  gravity and joint damping), the mass matrix (``CalcMassMatrix``) and the bias-plus-gravity
  term (inverse dynamics at ``a = 0``, also as ``CalcBiasTerm - CalcGravityGeneralizedForces``
  plus the joint damping ``D v``);
* every body's pose in the world, the toe points (``CassieKinematics.contact_points_W``), the
  rod length errors (``CassieKinematics.rod_closure_residual_m``) and the whole-body centre of
  mass (``CalcCenterOfMassPositionInWorld``);
* the seven contact-mode constraints of each foot, their velocity Jacobian and their second
  time derivative ``J a + Jdot v`` (``ContactMode.evaluate`` and
  ``ContactMode.constraint_acceleration``), which is where the symbolic model's own
  derivative machinery (``velocity_jacobian``, ``second_rate``, ``position_rate``) is used.

A last test checks that a non-unit quaternion (the unit one scaled by 1.7) gives the same
rotation as Drake's, which is homogeneous in the quaternion's norm: the optimizer evaluates
points whose quaternions are off the unit sphere.

Tolerance: absolute ``1e-9 * max(1, scale)``, with ``scale`` the largest magnitude of the
Drake array compared (inverse dynamics reach a few hundred N m, positions are O(1) m), so
the check is 1e-9 relative for large quantities and 1e-9 absolute for small ones. The
observed differences are at rounding level (below 1e-12 relative).
"""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
from pydrake.multibody.tree import BodyIndex, MultibodyForces

from cassie_model.contact import ContactMode
from cassie_model.kinematics import CassieKinematics
from cassie_model.parameters import SIDES
from cassie_model.symbolic import SymbolicCassie

SEEDS = range(5)
TOLERANCE = 1e-9


def _assert_close(actual, expected, name: str) -> None:
    """``actual`` equals ``expected`` to ``TOLERANCE * max(1, max |expected|)``."""
    expected = np.asarray(expected, dtype=float)
    actual = np.asarray(actual, dtype=float).reshape(expected.shape)
    scale = max(1.0, float(np.abs(expected).max()))
    np.testing.assert_allclose(actual, expected, rtol=0, atol=TOLERANCE * scale, err_msg=name)


def _random_state(plant, seed: int):
    """(q, v, a): random unit quaternion, pelvis in [-1, 1]^3, joints in [-1, 1], normal v, a."""
    rng = np.random.default_rng(seed)
    quat = rng.normal(size=4)
    quat /= np.linalg.norm(quat)
    joints = rng.uniform(-1.0, 1.0, plant.num_positions() - 7)
    q = np.concatenate([quat, rng.uniform(-1.0, 1.0, 3), joints])
    return q, rng.normal(size=plant.num_velocities()), rng.normal(size=plant.num_velocities())


def _damping_vector(plant) -> np.ndarray:
    """Per-velocity joint damping (N m s/rad) of the plant's joints."""
    damping = np.zeros(plant.num_velocities())
    for index in plant.GetJointIndices():
        joint = plant.get_joint(index)
        if joint.num_velocities() > 0:
            start = joint.velocity_start()
            damping[start : start + joint.num_velocities()] = joint.default_damping_vector()
    return damping


class _Evaluator:
    """Every symbolic quantity under test as one CasADi function of (q, v, a)."""

    def __init__(self, plant) -> None:
        self.plant = plant
        self.model = SymbolicCassie(plant)
        # every body but the world (index 0)
        self.body_names = [
            plant.get_body(BodyIndex(i)).name() for i in range(1, plant.num_bodies())
        ]
        q = ca.SX.sym("q", plant.num_positions())
        v, a = ca.SX.sym("v", plant.num_velocities()), ca.SX.sym("a", plant.num_velocities())
        model = self.model
        poses = model.body_poses_W(q)
        outputs = {
            "inverse_dynamics": model.inverse_dynamics(q, v, a),
            "bias": model.inverse_dynamics(q, v, ca.SX.zeros(plant.num_velocities())),
            "mass_matrix": model.mass_matrix(q),
            "com": model.center_of_mass_W(q),
            "rods": model.rod_lengths_error_m(q),
        }
        for name in self.body_names:
            R, p = poses[model.body_index(name)]
            outputs[f"R_{name}"], outputs[f"p_{name}"] = R, p
        for side in SIDES:
            phi = model.contact_phi(q, side)
            outputs[f"toe_{side}"] = model.toe_points_W(q, side)
            outputs[f"phi_{side}"] = phi
            outputs[f"J_{side}"] = model.velocity_jacobian(phi, q)
            outputs[f"acc_{side}"] = model.second_rate(phi, q, v, a)
        self.names = list(outputs)
        self.function = ca.Function("symbolic_cassie", [q, v, a], list(outputs.values()))

    def __call__(self, q, v, a) -> dict[str, np.ndarray]:
        return {n: np.asarray(r) for n, r in zip(self.names, self.function(q, v, a), strict=True)}


@pytest.fixture(scope="module")
def symbolic(fixed_plant) -> _Evaluator:
    return _Evaluator(fixed_plant)


@pytest.fixture(scope="module")
def context(fixed_plant):
    return fixed_plant.CreateDefaultContext()


def _evaluate_at(symbolic, context, seed):
    """A random state, the symbolic values there, and ``context`` set to it."""
    plant = symbolic.plant
    q, v, a = _random_state(plant, seed)
    plant.SetPositionsAndVelocities(context, np.concatenate([q, v]))
    return plant, q, v, a, symbolic(q, v, a)


@pytest.mark.parametrize("seed", SEEDS)
def test_dynamics_match_drake(symbolic, context, seed):
    """Inverse dynamics, mass matrix and the bias-plus-gravity term equal Drake's."""
    plant, q, v, a, values = _evaluate_at(symbolic, context, seed)
    forces = MultibodyForces(plant)
    plant.CalcForceElementsContribution(context, forces)
    _assert_close(values["inverse_dynamics"], plant.CalcInverseDynamics(context, a, forces),
                  "inverse dynamics")  # fmt: skip
    _assert_close(values["mass_matrix"], plant.CalcMassMatrix(context), "mass matrix")
    bias = plant.CalcInverseDynamics(context, np.zeros(plant.num_velocities()), forces)
    _assert_close(values["bias"], bias, "inverse dynamics at a = 0")
    # the same term from Drake's separate bias and gravity queries, plus joint damping
    bias_terms = (plant.CalcBiasTerm(context) - plant.CalcGravityGeneralizedForces(context)
                  + _damping_vector(plant) * v)  # fmt: skip
    _assert_close(values["bias"], bias_terms, "C(q, v) - tau_g(q) + D v")
    # and the dynamics are affine in a with the mass matrix as the slope
    _assert_close(values["inverse_dynamics"], bias + plant.CalcMassMatrix(context) @ a,
                  "M a + bias")  # fmt: skip


def _assert_poses_and_toes_match(symbolic, values, context) -> CassieKinematics:
    """Every body's pose and both feet's toe points equal Drake's at ``context``."""
    plant = symbolic.plant
    for name in symbolic.body_names:
        X = plant.EvalBodyPoseInWorld(context, plant.GetBodyByName(name))
        _assert_close(values[f"R_{name}"], X.rotation().matrix(), f"R_W{name}")
        _assert_close(values[f"p_{name}"], X.translation(), f"p_W{name}")
    kinematics = CassieKinematics(plant)
    for side in SIDES:
        _assert_close(values[f"toe_{side}"], kinematics.contact_points_W(context, side),
                      f"toe points {side}")  # fmt: skip
    return kinematics


@pytest.mark.parametrize("seed", SEEDS)
def test_kinematics_match_drake(symbolic, context, seed):
    """Body poses, toe points, rod length errors and the centre of mass equal Drake's."""
    plant, q, v, a, values = _evaluate_at(symbolic, context, seed)
    kinematics = _assert_poses_and_toes_match(symbolic, values, context)
    _assert_close(values["rods"], kinematics.rod_closure_residual_m(context), "rod errors")
    _assert_close(values["com"], plant.CalcCenterOfMassPositionInWorld(context), "CoM")


@pytest.mark.parametrize("side", SIDES)
@pytest.mark.parametrize("seed", SEEDS)
def test_contact_constraints_match_contact_mode(symbolic, context, seed, side):
    """phi, its velocity Jacobian and ``J a + Jdot v`` equal :class:`ContactMode`'s."""
    plant, q, v, a, values = _evaluate_at(symbolic, context, seed)
    mode = ContactMode(plant, side)
    phi, J, _ = mode.evaluate(context, with_bias=False)
    _assert_close(values[f"phi_{side}"], phi, f"phi {side}")
    _assert_close(values[f"J_{side}"], J, f"J {side}")
    _assert_close(values[f"acc_{side}"], mode.constraint_acceleration(context, a),
                  f"J a + Jdot v {side}")  # fmt: skip


def test_non_unit_quaternion_rotates_as_drake(symbolic, context):
    """A quaternion of norm 1.7 gives Drake's rotation, which is that of the unit one."""
    plant = symbolic.plant
    q, v, a = _random_state(plant, 11)
    scaled = q.copy()
    scaled[:4] *= 1.7
    values, unit_values = symbolic(scaled, v, a), symbolic(q, v, a)
    plant.SetPositionsAndVelocities(context, np.concatenate([scaled, v]))
    pelvis = plant.GetBodyByName("pelvis")
    R = plant.EvalBodyPoseInWorld(context, pelvis).rotation().matrix()
    _assert_close(values["R_pelvis"], R, "pelvis rotation, |quat| = 1.7")
    _assert_close(values["R_pelvis"], unit_values["R_pelvis"], "homogeneous in |quat|")
    _assert_close(values["R_pelvis"].T @ values["R_pelvis"], np.eye(3), "orthonormal")
    # the rotation carries through the tree: every body and the toe points follow Drake's
    _assert_poses_and_toes_match(symbolic, values, context)
