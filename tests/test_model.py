"""The shipped Cassie model against Agility's figures and the reference sheet."""

from __future__ import annotations

import numpy as np
import pytest
from agility_reference import forward_kinematics, load_bodies
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import (
    ForceElementIndex,
    RevoluteSpring,
)

from cassie_model.builder import ModelError, add_cassie, make_plant, model_path
from cassie_model.parameters import ACHILLES_HEEL_ANCHOR_M, ACHILLES_ROD_LENGTH_M, SIDES

AGILITY_LINK = {  # Agility body (after "left-"/"right-") -> our link (before "_left"/"_right")
    "hip-roll": "yaw",
    "hip-yaw": "hip",
    "hip-pitch": "thigh",
    "knee": "knee",
    "shin": "shin",
    "tarsus": "tarsus",
    "heel-spring": "heel_spring",
    "foot": "toe",
}
AGILITY_JOINT = {  # Agility hinge -> our joint
    "hip-roll": "hip_roll",
    "hip-yaw": "hip_yaw",
    "hip-pitch": "hip_pitch",
    "knee": "knee",
    "shin": "knee_joint",
    "tarsus": "ankle_joint",
    "heel-spring": "ankle_spring_joint",
    "foot": "toe",
}
INERTIA_TOL = 1e-9  # kg, kg m, kg m^2: the URDF writes Agility's numbers to 12 digits


class Lumped:
    """Mass, first moment and rotational inertia about a link origin, summed in numpy."""

    def __init__(self) -> None:
        self.mass, self.moment, self.inertia = 0.0, np.zeros(3), np.zeros((3, 3))

    def add(self, mass, com, inertia_com=None):
        com = np.asarray(com, dtype=float)
        inertia_com = np.zeros((3, 3)) if inertia_com is None else inertia_com
        self.mass += mass
        self.moment += mass * com
        self.inertia += inertia_com + mass * (com @ com * np.eye(3) - np.outer(com, com))
        return self


@pytest.fixture(scope="module")
def agility():
    return load_bodies()


def test_variants_load_strictly_with_expected_sizes():
    # make_plant parses with strict parsing: any parser warning raises.
    sizes = {}
    for variant in ("compliant", "fixed"):
        plant = make_plant(variant=variant)
        sizes[variant] = (plant.num_positions(), plant.num_velocities(), plant.num_actuators())
    assert sizes == {"compliant": (23, 22, 10), "fixed": (19, 18, 10)}


def test_unknown_variant_is_refused():
    with pytest.raises(ModelError, match="unknown model variant 'stiff'"):
        model_path("stiff")


def test_compliant_variant_has_the_four_leaf_springs(compliant_plant):
    springs = {}
    for i in range(compliant_plant.num_force_elements()):
        element = compliant_plant.get_force_element(ForceElementIndex(i))
        if isinstance(element, RevoluteSpring):
            springs[element.joint().name()] = element.default_stiffness()
    expected = {f"knee_joint_{s}": 1500.0 for s in SIDES}
    expected.update({f"ankle_spring_joint_{s}": 1250.0 for s in SIDES})
    assert springs == expected


def test_discrete_plant_closes_both_rods_with_distance_constraints():
    plant = MultibodyPlant(1e-3)
    add_cassie(plant, variant="compliant")
    plant.Finalize()
    assert plant.num_constraints() == 2


def test_total_mass_matches_agility(fixed_plant, agility):
    context = fixed_plant.CreateDefaultContext()
    assert fixed_plant.CalcTotalMass(context) == pytest.approx(
        sum(b.mass for b in agility.values()), abs=1e-9
    )
    assert fixed_plant.CalcTotalMass(context) == pytest.approx(33.312, abs=1e-6)


def _add_agility_body(lumped, body, X=None):
    R, p = (np.eye(3), np.zeros(3)) if X is None else (X[:3, :3], X[:3, 3])
    return lumped.add(body.mass, p + R @ body.com, R @ body.inertia @ R.T)


def _expected_links(agility, side):
    """Each link's Agility body plus the pieces the model merges into it (stated here)."""
    b = {k: agility[f"{side}-{k}"] for k in (*AGILITY_LINK, "knee-spring", "achilles-rod",
                                              "foot-crank", "plantar-rod")}  # fmt: skip
    expected = {link: _add_agility_body(Lumped(), b[part]) for part, link in AGILITY_LINK.items()}
    _add_agility_body(expected["knee"], b["knee-spring"], b["knee-spring"].X_PB)
    rod, fraction = b["achilles-rod"], b["achilles-rod"].com[0] / ACHILLES_ROD_LENGTH_M
    expected["thigh"].add(rod.mass * (1 - fraction), rod.X_PB[:3, 3])
    expected["heel_spring"].add(rod.mass * fraction, ACHILLES_HEEL_ANCHOR_M[side])
    crank, plantar = b["foot-crank"], b["plantar-rod"]
    expected["tarsus"].add(crank.mass, crank.X_PB[:3, 3] + crank.com)
    expected["tarsus"].add(plantar.mass, (crank.X_PB @ plantar.X_PB)[:3, 3] + plantar.com)
    return expected


def _assert_link_matches(plant, link, expected):
    M = plant.GetBodyByName(link).default_spatial_inertia()
    assert M.get_mass() == pytest.approx(expected.mass, abs=INERTIA_TOL), link
    np.testing.assert_allclose(M.get_mass() * M.get_com(), expected.moment, atol=INERTIA_TOL)
    I_O = M.CalcRotationalInertia().CopyToFullMatrix3()
    np.testing.assert_allclose(I_O, expected.inertia, atol=INERTIA_TOL, err_msg=link)


@pytest.mark.parametrize("side", SIDES)
def test_link_mass_com_and_inertia_match_agility(fixed_plant, agility, side):
    for link, expected in _expected_links(agility, side).items():
        _assert_link_matches(fixed_plant, f"{link}_{side}", expected)
    _assert_link_matches(
        fixed_plant, "pelvis", _add_agility_body(Lumped(), agility["cassie-pelvis"])
    )


def test_link_frames_equal_agility_body_frames_at_random_configurations(compliant_plant, agility):
    rng = np.random.default_rng(1)
    context = compliant_plant.CreateDefaultContext()
    for _ in range(5):
        qpos = {}
        for side in SIDES:
            for part, joint in AGILITY_JOINT.items():
                angle = rng.uniform(-1.0, 1.0)
                compliant_plant.GetJointByName(f"{joint}_{side}").set_angle(context, angle)
                qpos[f"{side}-{part}"] = angle
        poses = forward_kinematics(agility, qpos)
        for side in SIDES:
            for part, link in AGILITY_LINK.items():
                X = compliant_plant.GetFrameByName(f"{link}_{side}").CalcPoseInWorld(context)
                np.testing.assert_allclose(
                    X.GetAsMatrix4(), poses[f"{side}-{part}"], atol=1e-9, err_msg=link
                )


def test_joint_limits_torque_speed_and_rotor_inertia(fixed_plant):
    motor = {  # joint: (joint-side torque limit N m, speed limit rad/s, reflected inertia)
        "hip_roll": (112.5, 2900 * np.pi / 30 / 25, 0.038125),
        "hip_yaw": (112.5, 2900 * np.pi / 30 / 25, 0.038125),
        "hip_pitch": (195.2, 1300 * np.pi / 30 / 16, 0.09344),
        "knee": (195.2, 1300 * np.pi / 30 / 16, 0.09344),
        "toe": (45.0, 5500 * np.pi / 30 / 50, 0.01225),
    }
    for side in SIDES:
        for joint, (torque, speed, reflected) in motor.items():
            actuator = fixed_plant.GetJointActuatorByName(f"{joint}_{side}_motor")
            assert actuator.effort_limit() == pytest.approx(torque)
            assert actuator.joint().velocity_upper_limits()[0] == pytest.approx(speed)
            assert actuator.default_reflected_inertia() == pytest.approx(reflected, rel=1e-9)
            assert actuator.joint().default_damping() == pytest.approx(1.0)
    ranges = {  # left leg (rad); right hip roll mirrored
        "hip_roll_left": (-0.2618, 0.3927),
        "hip_roll_right": (-0.3927, 0.2618),
        "hip_yaw_left": (-0.3927, 0.3927),
        "hip_pitch_left": (-0.8727, 1.3963),
        "knee_left": (-2.8623, -0.6458),
        "ankle_joint_left": (0.8727, 2.9671),
        "toe_left": (-2.4435, -0.5236),
    }
    for name, (lo, hi) in ranges.items():
        joint = fixed_plant.GetJointByName(name)
        assert joint.position_lower_limits()[0] == pytest.approx(lo, abs=1e-4), name
        assert joint.position_upper_limits()[0] == pytest.approx(hi, abs=1e-4), name
