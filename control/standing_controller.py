"""A standing controller for testing the simulation: leg-shape PD plus gravity feedforward.

``u = u_ff + Kp (y_d - y) - Kd ydot`` per motor, with ``y = S q`` the angle the motor holds:
the hip motors their own joint; the knee motor the shin angle to the thigh, knee plus knee
spring (``knee + knee_joint``); the toe motor the foot angle to the shin, tarsus plus toe
(``ankle_joint + toe``). Holding these, rather than the motor joints alone, keeps the leg
chain at its rigid standing shape while the springs deflect under load, so the centre of
mass stays over the feet (with motor-joint PD the spring sag tips the robot forward off its
toes within 2 s). ``y_d`` comes from the solved standing
pose (:func:`cassie_model.standing.solve_standing_pose`, fixed model, transferred to the
simulated variant with the springs at rest) and ``u_ff`` its static torques
(:func:`cassie_model.standing.static_torques`). No balance feedback: the stiff legs and flat
feet hold the pelvis, which suffices on flat ground without pushes.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from cassie_model.builder import make_plant
from cassie_model.coordinates import CassieCoordinates
from cassie_model.standing import solve_standing_pose, static_torques

_CHAIN_JOINTS = {"knee": ("knee_joint_{side}",), "toe": ("ankle_joint_{side}",)}
"""Passive joints added to a motor's own joint in the angle it holds (see module docstring)."""


def _default_kp() -> dict[str, float]:
    return {"hip_roll": 400.0, "hip_yaw": 300.0, "hip_pitch": 400.0, "knee": 400.0, "toe": 300.0}


def _default_kd() -> dict[str, float]:
    return {"hip_roll": 2.5, "hip_yaw": 2.0, "hip_pitch": 2.5, "knee": 2.5, "toe": 1.25}


@dataclass(frozen=True)
class StandingGains:
    """PD gains per motor joint kind (both sides alike).

    The damping is low on purpose: higher damping drives a fast leg-spring chatter with the
    feet slipping (the spring angles are inside the loop; docs/benchmarks.md, "Reasons behind
    the controller's defaults").

    Attributes:
        kp_Nm_per_rad: proportional gains by joint kind (``"hip_roll"``, ..., ``"toe"``).
        kd_Nms_per_rad: derivative gains by joint kind.
    """

    kp_Nm_per_rad: dict[str, float] = field(default_factory=_default_kp)
    kd_Nms_per_rad: dict[str, float] = field(default_factory=_default_kd)


@dataclass
class StandingSetpoint:
    """Posture and feedforward of the standing controller.

    Attributes:
        q: standing positions of the simulated variant (world frame, feet on z = 0).
        u_ff_Nm: static motor torques (N m), in the simulated plant's actuator order.
    """

    q: np.ndarray
    u_ff_Nm: np.ndarray


def standing_setpoint(plant: MultibodyPlant, *, knee_rad: float = -1.2) -> StandingSetpoint:
    """Standing pose and static torques of the fixed model, mapped onto ``plant``'s variant.

    Args:
        plant: the finalized simulated plant (Cassie its only model).
        knee_rad: knee angle of the standing pose (rad).
    """
    fixed = make_plant(variant="fixed")
    pose = solve_standing_pose(knee_rad=knee_rad, plant=fixed)
    statics = static_torques(pose.q, plant=fixed)
    fixed_coords, coords = CassieCoordinates(fixed), CassieCoordinates(plant)
    u_by_name = dict(zip(fixed_coords.actuator_names, statics.u_Nm, strict=True))
    return StandingSetpoint(
        q=coords.transfer(pose.q, fixed_coords),
        u_ff_Nm=np.array([u_by_name[name] for name in coords.actuator_names]),
    )


class StandingController(LeafSystem):
    """Joint PD about a posture plus feedforward torques, on the motor joints.

    Input port 0 ``state_estimate``: ``[q; v]`` of ``plant``. Output port 0
    ``motor_torque``: torques (N m) in actuator order.

    Args:
        plant: the simulated plant (for the state layout and actuator joints).
        setpoint: posture and feedforward.
        gains: PD gains.
    """

    def __init__(
        self,
        plant: MultibodyPlant,
        setpoint: StandingSetpoint,
        gains: StandingGains | None = None,
    ) -> None:
        super().__init__()
        gains = gains if gains is not None else StandingGains()
        nq, nv = plant.num_positions(), plant.num_velocities()
        joints = [plant.get_joint_actuator(i).joint() for i in plant.GetJointActuatorIndices()]
        self._Sq, self._Sv = np.zeros((len(joints), nq)), np.zeros((len(joints), nv))
        kinds = []
        for row, joint in enumerate(joints):
            kind, side = joint.name().rsplit("_", 1)
            kinds.append(kind)
            for name in (joint.name(), *_CHAIN_JOINTS.get(kind, ())):
                if name.format(side=side) in _joint_names(plant):
                    chained = plant.GetJointByName(name.format(side=side))
                    self._Sq[row, chained.position_start()] = 1.0
                    self._Sv[row, chained.velocity_start()] = 1.0
        self._nq = nq
        self._kp = np.array([gains.kp_Nm_per_rad[k] for k in kinds])
        self._kd = np.array([gains.kd_Nms_per_rad[k] for k in kinds])
        self._y_desired = self._Sq @ setpoint.q
        self._u_ff = setpoint.u_ff_Nm
        self.DeclareVectorInputPort("state_estimate", nq + plant.num_velocities())
        self.DeclareVectorOutputPort("motor_torque", len(joints), self._calc_torque)

    def _calc_torque(self, context: Context, output: BasicVector) -> None:
        x = self.get_input_port(0).Eval(context)
        error = self._y_desired - self._Sq @ x[: self._nq]
        ydot = self._Sv @ x[self._nq :]
        output.SetFromVector(self._u_ff + self._kp * error - self._kd * ydot)


def _joint_names(plant: MultibodyPlant) -> set[str]:
    return {plant.get_joint(i).name() for i in plant.GetJointIndices()}
