"""The shipped Cassie model against Agility's figures and the reference sheet."""

from __future__ import annotations

import numpy as np
import pytest
from agility_reference import (
    center_of_mass_W,
    connect_point_on_body2,
    forward_kinematics,
    load_bodies,
    plantar_closure_rad,
)
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import (
    ForceElementIndex,
    RevoluteSpring,
)

from cassie_model.builder import ModelError, add_cassie, make_plant, model_path
from cassie_model.kinematics import CassieKinematics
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
TOE_LUMPING_RAD = np.deg2rad(-85.0)  # middle of Agility's toe range, where the crank is lumped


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


def _rot_z(angle):
    c, s = np.cos(angle), np.sin(angle)
    X = np.eye(4)
    X[:2, :2] = [[c, -s], [s, c]]
    return X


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
    # Foot crank and plantar rod, closed at TOE_LUMPING_RAD: the crank and the rod's crank-end
    # share at the crank pivot on the tarsus; the rod's foot-end share on the toe, carrying the
    # turning first moment of both (so that it turns with the toe).
    crank, plantar = b["foot-crank"], b["plantar-rod"]
    crank_rad, rod_rad = plantar_closure_rad(agility, side, TOE_LUMPING_RAD)
    X_crank = crank.X_PB @ _rot_z(crank_rad)
    X_rod = X_crank @ plantar.X_PB @ _rot_z(rod_rad)
    foot_fraction = plantar.com[0] / 0.35012  # rod CoM along its 0.35012 m anchor axis
    pivot = crank.X_PB[:3, 3]
    crank_end = plantar.mass * (1 - foot_fraction)
    turning = crank.mass * (X_crank[:3, :3] @ crank.com) + crank_end * (X_rod[:3, 3] - pivot)
    expected["tarsus"].add(crank.mass + crank_end, pivot)
    toe_mass = plantar.mass * foot_fraction
    X_toe = b["foot"].X_PB @ _rot_z(TOE_LUMPING_RAD)
    foot_point = connect_point_on_body2(agility, f"{side}-plantar-rod-eq")
    expected["toe"].add(toe_mass, foot_point + X_toe[:3, :3].T @ turning / toe_mass)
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
            if joint != "toe":  # the toe's carries the foot crank's too (test below)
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


def _crank_rate_ratio(agility, side, toe_rad, step=1e-6):
    """d(crank angle) / d(toe angle) of the closed plantar four-bar, by central difference."""
    high = plantar_closure_rad(agility, side, toe_rad + step)[0]
    low = plantar_closure_rad(agility, side, toe_rad - step)[0]
    return (high - low) / (2 * step)


@pytest.mark.parametrize("side", SIDES)
def test_toe_damping_carries_the_foot_crank_damping(fixed_plant, compliant_plant, agility, side):
    # The crank's damping b_c reflected onto the toe through the four-bar: b_c (dcrank/dtoe)^2.
    ratio = _crank_rate_ratio(agility, side, TOE_LUMPING_RAD)
    assert ratio == pytest.approx(1.008, abs=1e-3)
    crank, foot = agility[f"{side}-foot-crank"], agility[f"{side}-foot"]
    expected = foot.damping + crank.damping * ratio**2
    assert expected == pytest.approx(2.0165, abs=1e-4)
    for plant in (fixed_plant, compliant_plant):
        damping = plant.GetJointByName(f"toe_{side}").default_damping()
        assert damping == pytest.approx(expected, abs=1e-8)


def _random_closed_state(plant, kinematics, context, rng):
    """Set a random state of the compliant plant with both achilles rods closed.

    Pelvis pose uniform in orientation, position in a 2 m cube; every joint uniform over its
    range (heel spring, which has none, within +-0.1 rad); a leg whose rod cannot close in the
    tarsus range is drawn again. Returns the matching MJCF hinge angles and pelvis pose.
    """
    quaternion = rng.normal(size=4)
    quaternion /= np.linalg.norm(quaternion)
    X_WP = RigidTransform(Quaternion(quaternion), rng.uniform(-1, 1, 3))
    plant.SetFreeBodyPose(context, plant.GetBodyByName("pelvis"), X_WP)
    qpos = {}
    for side in SIDES:
        while True:
            for part, joint_name in AGILITY_JOINT.items():
                joint = plant.GetJointByName(f"{joint_name}_{side}")
                if joint_name == "ankle_joint":
                    continue
                lo, hi = joint.position_lower_limits()[0], joint.position_upper_limits()[0]
                lo, hi = (lo, hi) if np.isfinite(lo) else (-0.1, 0.1)
                qpos[f"{side}-{part}"] = rng.uniform(lo, hi)
                joint.set_angle(context, qpos[f"{side}-{part}"])
            try:
                qpos[f"{side}-tarsus"] = kinematics.close_rod(context, side)
                break
            except ValueError:  # no closure within the tarsus range
                continue
    return qpos, X_WP.GetAsMatrix4()


def test_whole_body_com_matches_agility_at_random_closed_configurations(compliant_plant, agility):
    # Agility's CoM with both loops closed: the achilles rod at the model's tarsus angle, the
    # plantar four-bar solved from the toe angle (agility_reference). Lumping the crank and
    # plantar rod at the crank's joint-zero pose (outside its range) is 0.3-0.8 mm off.
    context = compliant_plant.CreateDefaultContext()
    kinematics = CassieKinematics(compliant_plant)
    total = sum(b.mass for b in agility.values())
    assert compliant_plant.CalcTotalMass(context) == pytest.approx(total, abs=1e-9)
    rng = np.random.default_rng(14)
    errors = []
    for _ in range(6):
        qpos, X_WP = _random_closed_state(compliant_plant, kinematics, context, rng)
        assert np.abs(kinematics.rod_closure_residual_m(context)).max() < 1e-12
        ours = compliant_plant.CalcCenterOfMassPositionInWorld(context)
        errors.append(np.linalg.norm(ours - center_of_mass_W(agility, qpos, X_WP)))
    assert max(errors) < 0.05e-3, f"CoM off Agility's by {max(errors) * 1e3:.4f} mm"
