"""Closed-loop simulation of Cassie on flat ground: a discrete SAP plant in a Drake diagram.

The diagram holds a discrete ``MultibodyPlant`` (SAP contact solver, point contact) with
Cassie (the compliant variant by default: knee and heel leaf springs, achilles rods as SAP
distance constraints) and a ground half-space at world z = 0. The pelvis floats: nothing
welds or supports it. Joint damping is the URDF's (parsed into the joints, integrated
implicitly by the discrete plant).

Signals (SI units, world frame; state ``x = [q; v]`` as in :mod:`cassie_model.coordinates`):

* motor torque command (N m, one per actuator in actuator order), clipped to the joint-side
  effort limits of the URDF by a ``Saturation`` before the plant's actuation input;
* optional external forces (pushes): a system's list of ``ExternallyAppliedSpatialForce``,
  into the plant's applied spatial force input;
* ``state``: the true plant state;
* ``state_estimate``: what a controller sees, the true state plus optional zero-mean
  Gaussian noise (seeded, redrawn every time step; it is added to every coordinate,
  quaternion included, unnormalized) and an optional delay of whole time steps.

The plant's output ports are live (``SetUseSampledOutputPorts(False)``): the plant keeps no
abstract copy of each step's results and advances by a discrete update; a port such as the
contact results is computed from the current state and inputs when evaluated (the contact
solve of the step about to be taken from them). Discrete updates at the same time all read
the state before the step: a controller that updates on a discrete event sets the torque for
its next tick, and the estimate delay holds one plant step less than the delay it gives.

Contact: the ground and the four toe points (zero-radius spheres) carry the same material.
Drake combines point stiffnesses in series and SAP dissipation time constants by sum, so
each geometry gets twice the stiffness and half the time constant of the configured
effective pair values; friction (combined ``2 mu1 mu2 / (mu1 + mu2)``) is ``mu`` on both.
"""

import math
import os
import time
from dataclasses import dataclass, field

import numpy as np
from pydrake.common import RandomDistribution, RandomGenerator
from pydrake.common.yaml import yaml_load_typed
from pydrake.geometry import AddContactMaterial, ProximityProperties, RoleAssign
from pydrake.multibody.plant import (
    AddMultibodyPlantSceneGraph,
    ContactModel,
    CoulombFriction,
    DiscreteContactApproximation,
    MultibodyPlant,
)
from pydrake.multibody.tree import (
    ForceElementIndex,
    ModelInstanceIndex,
    RevoluteSpring,
    RotationalInertia,
    SpatialInertia,
)
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import Context, Diagram, DiagramBuilder, LeafSystem, OutputPort
from pydrake.systems.primitives import (
    Adder,
    DiscreteTimeDelay,
    Gain,
    RandomSource,
    Saturation,
)

from cassie_model.builder import VARIANTS, ModelError, add_cassie
from control.terrain import Terrain, add_terrain

MAX_TIME_STEP_S = 1e-3
"""Largest plant time step accepted (s)."""


@dataclass
class SimulationConfig:
    """Plant, ground contact and state-estimate options; a YAML file of it (keys equal to the
    field names, :func:`load_simulation_config`) describes a simulated plant that differs from
    the controller's model.

    Attributes:
        time_step_s: discrete plant period (s), in (0, 1 ms].
        friction_coefficient: Coulomb friction between toes and ground (dimensionless).
        contact_stiffness_N_per_m: effective normal stiffness of one toe-ground point contact.
        contact_relaxation_time_s: effective SAP dissipation time constant of one contact
            (s); the linear damping is this times the stiffness.
        variant: Cassie model variant, ``"compliant"`` or ``"fixed"``.
        position_noise_std: standard deviation of the noise added to every estimated
            position (rad or m; quaternion components are dimensionless).
        velocity_noise_std: standard deviation of the noise added to every estimated
            velocity (rad/s or m/s).
        noise_seed: seed of the noise generator.
        estimate_delay_steps: delay of the state estimate, in plant time steps.
        terrain: the ground (:mod:`control.terrain`).
        link_mass_scale: factor on every Cassie link's mass and rotational inertia.
        pelvis_payload_kg: mass added at the pelvis's centre of mass (kg).
        spring_stiffness_scale: factor on the knee and heel leaf-spring stiffnesses.
    """

    time_step_s: float = 5e-4
    friction_coefficient: float = 0.6
    contact_stiffness_N_per_m: float = 1e5
    contact_relaxation_time_s: float = 0.01
    variant: str = "compliant"
    position_noise_std: float = 0.0
    velocity_noise_std: float = 0.0
    noise_seed: int = 0
    estimate_delay_steps: int = 0
    terrain: Terrain = field(default_factory=Terrain)
    link_mass_scale: float = 1.0
    pelvis_payload_kg: float = 0.0
    spring_stiffness_scale: float = 1.0

    def __post_init__(self) -> None:
        self.validate()

    def validate(self) -> "SimulationConfig":
        """Check every value; returns self.

        Raises:
            ModelError: a bad value (the message names it).
        """
        if not 0.0 < self.time_step_s <= MAX_TIME_STEP_S:
            raise ModelError(f"time step {self.time_step_s} s is outside (0, 1 ms]")
        if self.friction_coefficient <= 0 or self.contact_stiffness_N_per_m <= 0:
            raise ModelError("friction coefficient and contact stiffness must be positive")
        if self.contact_relaxation_time_s < 0:
            raise ModelError("contact relaxation time must not be negative")
        if self.variant not in VARIANTS:
            raise ModelError(f"unknown model variant {self.variant!r}")
        if min(self.position_noise_std, self.velocity_noise_std) < 0:
            raise ModelError("noise standard deviations must not be negative")
        if self.estimate_delay_steps < 0:
            raise ModelError("the estimate delay must not be negative")
        for name in ("link_mass_scale", "spring_stiffness_scale"):
            value = getattr(self, name)
            if not (math.isfinite(value) and 0.1 <= value <= 10.0):
                raise ModelError(f"{name} {value} is outside [0.1, 10]")
        if not (math.isfinite(self.pelvis_payload_kg) and 0.0 <= self.pelvis_payload_kg <= 100):
            raise ModelError(f"pelvis_payload_kg {self.pelvis_payload_kg} is outside [0, 100]")
        if not isinstance(self.terrain, Terrain):
            raise ModelError(f"terrain {self.terrain!r} is not a terrain")
        self.terrain.validate()
        return self

    @property
    def has_noise(self) -> bool:
        return self.position_noise_std > 0 or self.velocity_noise_std > 0


@dataclass
class CassieSimulation:
    """A built simulation diagram and handles into it.

    Attributes:
        diagram: the diagram; exports ``state`` and ``state_estimate`` outputs, and a
            ``motor_torque`` input (N m) unless a controller was wired in.
        parts: the plant side it was built from (plant, options, saturation, estimate).
    """

    diagram: Diagram
    parts: "SimulatedCassie"

    @property
    def plant(self) -> MultibodyPlant:
        """The discrete Cassie plant inside :attr:`diagram`."""
        return self.parts.plant

    @property
    def config(self) -> SimulationConfig:
        """The options it was built with."""
        return self.parts.config

    @property
    def estimate_delay(self) -> DiscreteTimeDelay | None:
        """The estimate delay block (``None`` without delay)."""
        return self.parts.estimate_delay

    @property
    def u_limit_Nm(self) -> np.ndarray:
        """Effort limit per actuator (N m), in actuator order."""
        return self.parts.u_limit_Nm

    @property
    def state_output(self) -> OutputPort:
        return self.diagram.GetOutputPort("state")

    @property
    def estimate_output(self) -> OutputPort:
        return self.diagram.GetOutputPort("state_estimate")


def _contact_material(config: SimulationConfig) -> ProximityProperties:
    """Per-geometry material whose pairwise combination gives the configured contact."""
    properties = ProximityProperties()
    mu = config.friction_coefficient
    AddContactMaterial(
        properties,
        point_stiffness=2.0 * config.contact_stiffness_N_per_m,
        friction=CoulombFriction(mu, mu),
    )
    properties.AddProperty("material", "relaxation_time", config.contact_relaxation_time_s / 2)
    return properties


@dataclass
class SimulatedCassie:
    """The plant side of a simulation diagram being built (see :func:`add_simulated_cassie`).

    Attributes:
        builder: the diagram builder holding it.
        plant: the discrete Cassie plant with the ground.
        config: the options it was built with.
        saturation: the effort-limit saturation; its input is the motor torque command (N m).
        estimate: the output port of the state estimate (true state, noise, delay).
        estimate_delay: the estimate delay block (``None`` without delay).
        u_limit_Nm: effort limit per actuator (N m), in actuator order.
        instance: Cassie's model instance in the plant.
    """

    builder: DiagramBuilder
    plant: MultibodyPlant
    config: SimulationConfig
    saturation: Saturation
    estimate: OutputPort
    estimate_delay: DiscreteTimeDelay | None
    u_limit_Nm: np.ndarray
    instance: ModelInstanceIndex

    def build(self) -> "CassieSimulation":
        """Export ``state`` and ``state_estimate`` (and ``motor_torque`` if the saturation's
        input is still free) and build the diagram."""
        self.builder.ExportOutput(self.plant.get_state_output_port(), "state")
        self.builder.ExportOutput(self.estimate, "state_estimate")
        if not self.builder.IsConnectedOrExported(self.saturation.get_input_port()):
            self.builder.ExportInput(self.saturation.get_input_port(), "motor_torque")
        return CassieSimulation(diagram=self.builder.Build(), parts=self)


def add_simulated_cassie(
    builder: DiagramBuilder, config: SimulationConfig | None = None
) -> SimulatedCassie:
    """Add the plant, the ground, the effort limits and the state estimate to ``builder``.

    Controllers, command sources, pushes and loggers are then made on
    :attr:`SimulatedCassie.plant` itself (one plant) and wired to its ports.
    """
    config = config if config is not None else SimulationConfig()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, config.time_step_s)
    plant.set_discrete_contact_approximation(DiscreteContactApproximation.kSap)
    plant.set_contact_model(ContactModel.kPoint)
    plant.SetUseSampledOutputPorts(False)  # live ports: no per-step copy of the step's results
    model = add_cassie(plant, variant=config.variant)
    material = _contact_material(config)
    add_terrain(plant, config.terrain, material)
    for body_index in plant.GetBodyIndices(model.instance):
        for geometry in plant.GetCollisionGeometriesForBody(plant.get_body(body_index)):
            scene_graph.AssignRole(plant.get_source_id(), geometry, material, RoleAssign.kReplace)
    plant.Finalize()

    u_limit = np.array(
        [plant.get_joint_actuator(i).effort_limit() for i in plant.GetJointActuatorIndices()]
    )
    saturation = builder.AddNamedSystem("effort_limits", Saturation(-u_limit, u_limit))
    builder.Connect(saturation.get_output_port(), plant.get_actuation_input_port())

    estimate = _add_estimate(builder, plant, config)
    delay = None
    if config.estimate_delay_steps > 0:
        size = plant.num_multibody_states()
        # the block updates with the plant's step, from the state before it, so it holds one
        # step less than the delay
        delay = builder.AddNamedSystem(
            "estimate_delay",
            DiscreteTimeDelay(config.time_step_s, config.estimate_delay_steps - 1, size),
        )
        builder.Connect(estimate, delay.get_input_port())
        estimate = delay.get_output_port()
    return SimulatedCassie(builder, plant, config, saturation, estimate, delay, u_limit,
                           model.instance)  # fmt: skip


def build_simulation(
    config: SimulationConfig | None = None,
    controller: LeafSystem | None = None,
    *,
    external_force: LeafSystem | None = None,
) -> CassieSimulation:
    """Build the simulation diagram, optionally closed through a controller.

    Args:
        config: options (defaults if omitted).
        controller: a system with the state estimate (size nq + nv) as input port 0 and the
            motor torques (N m, size nu) as output port 0. Without it the diagram exports the
            torque command as its ``motor_torque`` input.
        external_force: a system whose output port 0 is a list of
            ``ExternallyAppliedSpatialForce`` (pushes), wired to the plant's applied spatial
            force input.
    """
    sim = add_simulated_cassie(DiagramBuilder(), config)
    builder = sim.builder
    if external_force is not None:
        builder.AddSystem(external_force)
        builder.Connect(
            external_force.get_output_port(0), sim.plant.get_applied_spatial_force_input_port()
        )
    if controller is not None:
        builder.AddSystem(controller)
        builder.Connect(sim.estimate, controller.get_input_port(0))
        builder.Connect(controller.get_output_port(0), sim.saturation.get_input_port())
    return sim.build()


def _add_estimate(builder: DiagramBuilder, plant: MultibodyPlant, config: SimulationConfig):
    """The plant state, plus seeded Gaussian noise if configured (an output port)."""
    if not config.has_noise:
        return plant.get_state_output_port()
    nq, nv = plant.num_positions(), plant.num_velocities()
    source = builder.AddNamedSystem(
        "estimate_noise",
        RandomSource(RandomDistribution.kGaussian, nq + nv, config.time_step_s),
    )
    std = np.concatenate(
        [np.full(nq, config.position_noise_std), np.full(nv, config.velocity_noise_std)]
    )
    scale = builder.AddNamedSystem("estimate_noise_std", Gain(std))
    adder = builder.AddNamedSystem("noisy_state", Adder(2, nq + nv))
    builder.Connect(source.get_output_port(), scale.get_input_port())
    builder.Connect(plant.get_state_output_port(), adder.get_input_port(0))
    builder.Connect(scale.get_output_port(), adder.get_input_port(1))
    return adder.get_output_port()


def make_simulator(
    sim: CassieSimulation, q0: np.ndarray, v0: np.ndarray | None = None
) -> Simulator:
    """A simulator started at ``(q0, v0)`` (``v0`` zero if omitted), noise seeded.

    The delay buffer starts filled with the initial state, so a delayed estimate reads the
    initial state until the delay has elapsed.
    """
    simulator = Simulator(sim.diagram)
    context = simulator.get_mutable_context()
    if sim.config.has_noise:
        sim.diagram.SetRandomContext(context, RandomGenerator(sim.config.noise_seed))
    plant_context = sim.plant.GetMyMutableContextFromRoot(context)
    _apply_mismatch(sim, plant_context)
    v0 = np.zeros(sim.plant.num_velocities()) if v0 is None else v0
    sim.plant.SetPositionsAndVelocities(plant_context, np.concatenate([q0, v0]))
    if sim.estimate_delay is not None:
        delay_context = sim.estimate_delay.GetMyMutableContextFromRoot(context)
        buffer = delay_context.get_mutable_discrete_state_vector()
        x0 = np.concatenate([q0, v0])
        buffer.SetFromVector(np.tile(x0, buffer.size() // len(x0)))
    simulator.Initialize()
    return simulator


def _apply_mismatch(sim: CassieSimulation, plant_context: Context) -> None:
    """Set the simulated plant's link masses and spring stiffnesses of its configuration in
    its context (the controller's own contexts keep the nominal model)."""
    config, plant = sim.config, sim.plant
    for index in plant.GetBodyIndices(sim.parts.instance):
        body = plant.get_body(index)
        nominal = body.default_spatial_inertia()
        mass = nominal.get_mass()
        if mass == 0.0:
            continue
        com = nominal.get_com()
        central = nominal.Shift(com).CalcRotationalInertia().CopyToFullMatrix3()
        scale = config.link_mass_scale
        mass, central = mass * scale, central * scale
        if body.name() == "pelvis":
            mass += config.pelvis_payload_kg  # a point mass at the pelvis's centre of mass
        body.SetSpatialInertiaInBodyFrame(
            plant_context,
            SpatialInertia.MakeFromCentralInertia(mass, com, _rotational_inertia(central)),
        )
    for index in range(plant.num_force_elements()):
        element = plant.get_force_element(ForceElementIndex(index))
        if isinstance(element, RevoluteSpring):
            stiffness = element.default_stiffness() * config.spring_stiffness_scale
            element.SetStiffness(plant_context, stiffness)


def _rotational_inertia(matrix: np.ndarray) -> RotationalInertia:
    return RotationalInertia(matrix[0, 0], matrix[1, 1], matrix[2, 2],
                             matrix[0, 1], matrix[0, 2], matrix[1, 2])  # fmt: skip


def load_simulation_config(path: str | os.PathLike[str]) -> SimulationConfig:
    """A :class:`SimulationConfig` from YAML (``yaml_load_typed``: keys equal to the field
    names, unknown keys an error), validated.

    Raises:
        ModelError: an unreadable file or a bad value (one line naming it).
    """
    try:
        config = yaml_load_typed(schema=SimulationConfig, filename=str(path))
    except (OSError, RuntimeError, ValueError, TypeError, AssertionError) as error:
        first = str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__
        raise ModelError(f"plant config {path}: {first}") from None
    try:
        return config.validate()
    except ModelError as error:
        raise ModelError(f"plant config {path}: {error}") from None


@dataclass
class Recording:
    """Positions sampled along a simulation run.

    Attributes:
        times_s: sample times (s), from the start time, evenly spaced.
        positions: (nq, len(times_s)) generalized positions at those times.
        wall_time_s: wall-clock time spent advancing the simulator (s).
    """

    times_s: np.ndarray
    positions: np.ndarray
    wall_time_s: float

    @property
    def real_time_factor(self) -> float:
        """Simulated time per wall-clock time (1 = real time)."""
        return float((self.times_s[-1] - self.times_s[0]) / self.wall_time_s)


def record(
    sim: CassieSimulation, simulator: Simulator, duration_s: float, *, rate_hz: float = 50.0
) -> Recording:
    """Advance ``simulator`` by ``duration_s`` and sample the plant positions at ``rate_hz``.

    The result feeds :func:`cassie_model.visualize.replay_html` directly
    (``replay_html(r.times_s, r.positions, variant=sim.config.variant)``).
    """
    context = simulator.get_context()
    plant_context = sim.plant.GetMyContextFromRoot(context)
    start = context.get_time()
    times = start + np.arange(int(round(duration_s * rate_hz)) + 1) / rate_hz
    positions = np.empty((sim.plant.num_positions(), len(times)))
    wall = 0.0
    for k, t in enumerate(times):
        tic = time.perf_counter()
        simulator.AdvanceTo(t)
        wall += time.perf_counter() - tic
        positions[:, k] = sim.plant.GetPositions(plant_context)
    return Recording(times_s=times, positions=positions, wall_time_s=wall)


def ground_reaction_force_W(sim: CassieSimulation, context: Context) -> np.ndarray:
    """Total contact force of the ground on the robot (N, world frame) at a root context."""
    plant = sim.plant
    results = plant.get_contact_results_output_port().Eval(plant.GetMyContextFromRoot(context))
    world = plant.world_body().index()
    total = np.zeros(3)
    for i in range(results.num_point_pair_contacts()):
        info = results.point_pair_contact_info(i)
        force_on_B = info.contact_force()  # force on body B, world frame
        total += -force_on_B if info.bodyB_index() == world else force_on_B
    return total
