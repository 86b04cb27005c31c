"""Add the project's Cassie to a Drake ``MultibodyPlant``, in one of two variants.

* ``compliant``: shin (knee) and heel leaf springs as revolute joints with ``RevoluteSpring``
  force elements; 23 positions, 22 velocities.
* ``fixed``: both springs welded at zero deflection; 19 positions, 18 velocities. This is the
  variant that gait optimization uses.

Both keep the achilles four-bar closed: :mod:`cassie_model.closure` gives the closure as a
kinematic constraint function for optimization, and :func:`add_cassie` adds Drake distance
constraints (solved by SAP) when the plant is discrete, for simulation.
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib.resources import files
from pathlib import Path

from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import (
    AddMultibodyPlantSceneGraph,
    DiscreteContactApproximation,
    MultibodyPlant,
)
from pydrake.multibody.tree import ModelInstanceIndex, RevoluteSpring
from pydrake.systems.framework import DiagramBuilder

from cassie_model.parameters import (
    ACHILLES_HEEL_ANCHOR_M,
    ACHILLES_ROD_LENGTH_M,
    ACHILLES_THIGH_ANCHOR_M,
    HEEL_SPRING_STIFFNESS_NM_PER_RAD,
    KNEE_SPRING_STIFFNESS_NM_PER_RAD,
    SIDES,
)

VARIANTS = ("compliant", "fixed")
"""Model variants: with leaf springs, or springs held rigid at rest."""


class ModelError(ValueError):
    """A bad request to the model layer (unknown variant, impossible pose, ...)."""


def model_path(variant: str) -> Path:
    """URDF file of a variant.

    Raises:
        ModelError: if ``variant`` is not one of :data:`VARIANTS`.
    """
    if variant not in VARIANTS:
        raise ModelError(f"unknown model variant {variant!r}; choose one of {', '.join(VARIANTS)}")
    return Path(str(files("cassie_model") / "models" / f"cassie_{variant}.urdf"))


@dataclass(frozen=True)
class CassieModel:
    """What :func:`add_cassie` added: the model instance and its variant."""

    instance: ModelInstanceIndex
    variant: str


def add_cassie(plant: MultibodyPlant, *, variant: str = "fixed") -> CassieModel:
    """Parse Cassie into ``plant`` (before ``Finalize``) and add springs and rod constraints.

    Parsing is strict: a parser warning is an error. On a discrete plant the achilles rods
    become Drake distance constraints, which need the SAP solver; the plant's discrete
    contact approximation is set to SAP unless one that supports constraints is set already.

    Args:
        plant: an unfinalized plant.
        variant: ``"compliant"`` or ``"fixed"``.
    """
    path = model_path(variant)
    parser = Parser(plant)
    parser.SetStrictParsing()
    (instance,) = parser.AddModels(str(path))
    if variant == "compliant":
        for side in SIDES:
            for joint_name, stiffness in (
                (f"knee_joint_{side}", KNEE_SPRING_STIFFNESS_NM_PER_RAD),
                (f"ankle_spring_joint_{side}", HEEL_SPRING_STIFFNESS_NM_PER_RAD),
            ):
                joint = plant.GetJointByName(joint_name, instance)
                plant.AddForceElement(RevoluteSpring(joint, 0.0, stiffness))
    if plant.time_step() > 0:
        if plant.get_discrete_contact_approximation() == DiscreteContactApproximation.kTamsi:
            plant.set_discrete_contact_approximation(DiscreteContactApproximation.kSap)
        for side in SIDES:
            plant.AddDistanceConstraint(
                plant.GetBodyByName(f"thigh_{side}", instance),
                ACHILLES_THIGH_ANCHOR_M[side],
                plant.GetBodyByName(f"heel_spring_{side}", instance),
                ACHILLES_HEEL_ANCHOR_M[side],
                ACHILLES_ROD_LENGTH_M,
            )
    return CassieModel(instance=instance, variant=variant)


def make_plant(*, variant: str = "fixed", time_step_s: float = 0.0) -> MultibodyPlant:
    """A finalized plant holding Cassie alone (no ground, no scene graph).

    With ``time_step_s == 0`` it is continuous (for optimization and kinematics).
    """
    plant = MultibodyPlant(time_step_s)
    add_cassie(plant, variant=variant)
    plant.Finalize()
    return plant


def make_plant_with_scene_graph(
    *, variant: str = "fixed", time_step_s: float = 0.0
) -> tuple[DiagramBuilder, MultibodyPlant, object]:
    """A builder with Cassie in a plant connected to a scene graph (plant not finalized)."""
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, time_step_s)
    add_cassie(plant, variant=variant)
    return builder, plant, scene_graph
