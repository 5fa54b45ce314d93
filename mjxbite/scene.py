"""Scene tiers: one compiled MuJoCo model per sweep, chosen by what the question needs.

- ``mocap``: kinematic spoon (welded to a mocap target) + soft head. No arm dynamics.
- ``arm``: xArm-6 (or any registered arm) holding the spoon on its flange + soft head; the arm's
  position servos follow joint targets solved offline by differential IK.
- ``rigid``: kinematic spoon + a rigid head proxy (boxes and capsules around a mouth opening, hinged
  mandible); no flex, so MJX-JAX can run it.

The head sits with its mouth frame at the world origin (world = mouth frame), so trajectories written in
the mouth frame drive every head. Every trajectory of a grid differs only through per-step arrays
(``ctrl``, ``mocap_pos``, ``mocap_quat``): a tier compiles once per sweep. A scene without a flex also
compiles a twin of its model with one contact sensor per head geom (:class:`ContactSensorModel`), the
same physics with the spoon's contacts reduced in C, for the C engine's batched rollouts.

Only the spoon makes contacts: the flex and the skull never touch each other after skinning, arm geoms
collide with nothing, so every contact the engines see is a spoon-head contact.
"""

from __future__ import annotations

import dataclasses
import hashlib
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from mjxbite.errors import Error
from mjxbite.head.build import HEAD_BITS, SKULL_BITS, BuiltHead, compile_model
from mjxbite.readout import (
    CONTACT_SLOT_FIELDS,
    CONTACT_SLOT_WIDTH,
    ContactSensors,
    ReadoutSpec,
    SensorLayout,
    Tissue,
    build_surface_map,
)
from mjxbite.spoon import Spoon, spoon_for
from mjxbite.trajectory import TrajectoryBatch
from mjxbite.types import (
    ElasticModel,
    ForceLimit,
    Integrator,
    SkinningRule,
    Solver,
    resolve_integrator,
    values,
)

if TYPE_CHECKING:
    from mjxbite.config import SweepConfig

__all__ = [
    "CONTACT_SENSOR_SLOTS",
    "TIERS",
    "ContactSensorModel",
    "Controls",
    "JawTorqueLaw",
    "controls_for",
    "head_from_config",
    "readout_spec",
    "scene_from_config",
    "Scene",
    "SceneError",
    "SceneOptions",
    "build_scene",
    "contact_sensor_model",
]

SPOON_BODY = "spoon"
SPOON_TARGET = "spoon_target"
SPOON_SITE = "spoon_tip"
NET_SENSOR = "spoon_netforce"
JAW_SENSOR = "jaw_angle"
TIP_POS_SENSOR = "spoon_tip_pos"
KINETIC_SENSOR = "kinetic_energy"
#: Contacts this far behind the mouth frame's origin or less are lip contacts (heads may set their own).
LIP_ZONE_DEPTH_M = 0.012
#: The spoon-tissue contact's time constant (s): MuJoCo's default solref, which the scenes used before it
#: was an option (SceneOptions.tissue_contact_timeconst_s, :func:`_tissue_contact`).
TISSUE_CONTACT_TIMECONST_S = 0.02
#: The spoon-tissue contact's impedance (solimp dmin, dmax) over a 1 mm width of penetration: MuJoCo's
#: default (0.9, 0.95), which the scenes used before it was an option.
TISSUE_CONTACT_IMPEDANCE = (0.9, 0.95)
TISSUE_CONTACT_WIDTH_M = 0.001
#: Arm base in the mouth/world frame: in front of and below the mouth, facing it, within easy reach.
ARM_BASE_POS = (0.42, 0.0, -0.30)


class SceneError(Error, ValueError):
    """A scene that cannot be built from the given head and options."""


@dataclass(frozen=True)
class ContactSensorModel:
    """A scene's model with a contact sensor per head geom after its own sensors
    (:class:`mjxbite.readout.ContactSensors`): the same physics bit for bit, a longer ``sensordata``.

    A batched C rollout records the spoon's contacts there, reduced in C, so that no step of a bite needs
    Python (``mjxbite.engines.cpu``).
    """

    model: mujoco.MjModel
    sensors: ContactSensors


@dataclass(frozen=True)
class SceneOptions:
    """Physics options of a scene (the config's ``[scene]`` section maps onto this)."""

    tier: str = "mocap"
    timestep_s: float = 1e-3
    integrator: str = "auto"  # discrete for a soft head (flex), implicitfast for the rigid tier
    solver: str = "CG"
    iterations: int = 50
    tolerance: float = 1e-8
    gravity: bool = True
    robot: str = "xarm6"
    spoon: str = "box"  # a SpoonKind: which registered spoon (mjxbite.spoon.SPOONS) the scene holds
    tissue_contact_timeconst_s: float = TISSUE_CONTACT_TIMECONST_S
    tissue_contact_dmin: float = TISSUE_CONTACT_IMPEDANCE[0]
    tissue_contact_dmax: float = TISSUE_CONTACT_IMPEDANCE[1]


@dataclass(frozen=True)
class JawTorqueLaw:
    """The closed-loop bite's jaw: the head's mandible servo made a torque motor that the engine drives.

    While closing, the engine applies the servo's own stiffness term, ``kp (target - q)`` (its damping
    kv moved into the hinge's damping, which the integrator treats implicitly as it did the servo's);
    the closing torque never exceeds ``cap_nm``. Once the cap is reached or the bite is detected the
    jaw holds that torque, not a position (``docs/trajectory.md``, "Closed-loop bite").
    """

    kp_nm_per_rad: float
    cap_nm: float
    qpos_adr: int  # the jaw hinge's qpos address, which the engine reads before each step


def _torque_jaw(spec: mujoco.MjSpec, cap_nm: float) -> float:
    """Turn the head's jaw servo into a torque motor (its kv into the hinge's damping); returns its kp."""
    act = spec.actuator("jaw")
    kp, kv = float(act.gainprm[0]), float(-act.biasprm[2])
    torque = np.array(act.forcerange, dtype=np.float64)
    if cap_nm > -torque[0]:
        raise SceneError(
            f"timing.jaw_torque_cap_nm={cap_nm:g} exceeds the jaw actuator's torque limit {-torque[0]:g} N m"
        )
    act.set_to_motor()
    act.ctrlrange = list(torque)
    hinge = spec.joint("jaw")
    hinge.damping = np.asarray(hinge.damping, dtype=np.float64) + kv
    return kp


@dataclass
class Scene:
    """A compiled scene and how per-step arrays reach it."""

    tier: str
    model: mujoco.MjModel
    head_info: dict
    options: SceneOptions
    jaw_actuator: int
    mocap_id: int | None  # the spoon's mocap index (kinematic tiers)
    arm_actuators: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    arm_qpos_adr: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    init_qpos: np.ndarray | None = None
    xml: str = ""  # the scene as MJCF, for provenance
    readout: ReadoutSpec | None = None
    head_xml: str = ""  # the head it was built from (with head_info: enough to build it again elsewhere)
    jaw_law: JawTorqueLaw | None = None  # closed-loop bite scenes; None: the jaw is a position servo
    contact_sensor_model: ContactSensorModel | None = None  # scenes without a flex

    @property
    def has_flex(self) -> bool:
        return self.model.nflex > 0

    @property
    def lip_zone_depth_m(self) -> float:
        return self.readout.lip_zone_depth_m

    @property
    def max_insertion_depth_mm(self) -> float | None:
        """The head's cavity depth: the deepest insertion a bite may ask for (None: no limit known)."""
        depth = self.head_info.get("cavity_depth_mm") if self.head_info else None
        return None if depth is None else float(depth)

    @property
    def xml_sha256(self) -> str:
        """sha256 of the scene's MJCF: what a results file records, resume and Ray actors compare."""
        return hashlib.sha256(self.xml.encode()).hexdigest()

    def initial_state(self) -> np.ndarray:
        """Full physics state at t = 0 (the arm, if any, already at its start configuration)."""
        data = mujoco.MjData(self.model)
        if self.init_qpos is not None:
            data.qpos[:] = self.init_qpos
        mujoco.mj_forward(self.model, data)
        size = mujoco.mj_stateSize(self.model, mujoco.mjtState.mjSTATE_FULLPHYSICS)
        state = np.empty(size)
        mujoco.mj_getState(self.model, data, state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
        return state


def _spoon(options: SceneOptions) -> Spoon:
    try:
        return spoon_for(options.spoon)
    except ValueError as exc:
        raise SceneError(str(exc)) from None


def _add_spoon(body: mujoco.MjsBody, spoon: Spoon, mass_kg: float) -> None:
    """The spoon's geoms (colliding with head and skull), its tip site and its explicit inertia."""
    spoon.add_geoms(body, HEAD_BITS | SKULL_BITS)
    body.add_site(name=SPOON_SITE, size=[0.002, 0, 0], rgba=[1, 0, 0, 1])
    _spoon_inertial(body, mass_kg, spoon.length_m)


def _spoon_inertial(body: mujoco.MjsBody, mass_kg: float, length_m: float) -> None:
    # Geom-derived inertia would weigh the bowl's geoms as solid steel: give the mass explicitly, as a
    # rod about its middle; the roll inertia gets the same floor as the others, since a near-zero roll
    # inertia makes a stiff weld or servo unstable at a millisecond step.
    body.explicitinertial = True
    body.mass = mass_kg
    body.ipos = [-length_m / 2, 0, 0]
    rod = mass_kg * length_m**2 / 12
    body.inertia = [rod / 4, rod, rod]


def _add_sensors(spec: mujoco.MjSpec, options: SceneOptions, has_jaw: bool) -> None:
    # Sensors carry what is not a contact (and the net force, a sum over all of them): C MuJoCo and
    # MuJoCo Warp fill sensordata alike. Contacts themselves are read whole by each engine
    # (mjxbite.readout): a contact sensor has a fixed number of slots.
    spec.add_sensor(
        name=NET_SENSOR,
        type=mujoco.mjtSensor.mjSENS_CONTACT,
        objtype=mujoco.mjtObj.mjOBJ_BODY,
        objname=SPOON_BODY,
        intprm=[_contact_dataspec("force"), 3, 1],  # netforce
        dim=3,
    )
    if has_jaw:
        spec.add_sensor(
            name=JAW_SENSOR,
            type=mujoco.mjtSensor.mjSENS_JOINTPOS,
            objtype=mujoco.mjtObj.mjOBJ_JOINT,
            objname="jaw",
        )
    spec.add_sensor(
        name=TIP_POS_SENSOR,
        type=mujoco.mjtSensor.mjSENS_FRAMEPOS,
        objtype=mujoco.mjtObj.mjOBJ_SITE,
        objname=SPOON_SITE,
    )
    spec.add_sensor(name=KINETIC_SENSOR, type=mujoco.mjtSensor.mjSENS_E_KINETIC)


_CONDATA = ("found", "force", "torque", "dist", "pos", "normal", "tangent")
_REDUCE_NONE = 0  # a contact sensor lists its matches in data.contact's order


def _contact_dataspec(*names: str) -> int:
    return sum(1 << _CONDATA.index(n) for n in names)


#: Contacts each head geom's contact sensor lists (:func:`contact_sensor_model`). A step with more is read
#: whole from ``data.contact``; the default rigid head has at most 6 a geom (alpha 110 deg, d 100 mm).
CONTACT_SENSOR_SLOTS = 8


def contact_sensor_model(
    spec: mujoco.MjSpec, model: mujoco.MjModel, readout: ReadoutSpec, slots: int = CONTACT_SENSOR_SLOTS
) -> ContactSensorModel | None:
    """:class:`ContactSensorModel` of the scene compiled from ``spec`` as ``model`` (``spec`` is not changed).

    None where the model has a flex (a sensor names no flex element, so no vertex loads), no head geom, a
    head geom without a name (a sensor refers to it by name), explicit contact pairs, or a ``margin`` or
    ``gap`` on a geom the spoon touches: a sensor lists contacts that MuJoCo leaves out of the contact
    problem alike, and with both 0 those sit at a distance of 0 or more, which the readout then reads
    whole (:func:`mjxbite.readout.contact_sensor_records`).
    """
    head = np.flatnonzero(readout.geom_tissue != int(Tissue.NONE))
    names = [model.geom(int(g)).name for g in head]
    touching = np.concatenate([head, readout.spoon_geoms])
    margins = np.concatenate([model.geom_margin[touching], model.geom_gap[touching]])
    if model.nflex or not head.size or not all(names) or model.npair or (margins != 0).any():
        return None
    twin = spec.copy()
    for name in names:
        twin.add_sensor(
            name=f"spoon_contacts_{name}",
            type=mujoco.mjtSensor.mjSENS_CONTACT,
            objtype=mujoco.mjtObj.mjOBJ_BODY,
            objname=SPOON_BODY,
            reftype=mujoco.mjtObj.mjOBJ_GEOM,
            refname=name,
            intprm=[_contact_dataspec(*CONTACT_SLOT_FIELDS), _REDUCE_NONE, slots],
            dim=slots * CONTACT_SLOT_WIDTH,
        )
    compiled = _compile(twin)
    sensors = ContactSensors(
        first_adr=int(compiled.sensor_adr[model.nsensor]),
        tissue=readout.geom_tissue[head].astype(np.int8),
        slots=slots,
    )
    # compiled in order after the scene's own sensors, each right after the one before
    assert (
        compiled.sensor_adr[model.nsensor :] == sensors.first_adr + sensors.dim * np.arange(len(head))
    ).all()
    return ContactSensorModel(model=compiled, sensors=sensors)


#: MuJoCo's value of each choice of :mod:`mjxbite.types`.
_INTEGRATORS = {
    Integrator.DISCRETE: mujoco.mjtIntegrator.mjINT_DISCRETE,
    Integrator.EULER: mujoco.mjtIntegrator.mjINT_EULER,
    Integrator.IMPLICITFAST: mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
}
_SOLVERS = {Solver.CG: mujoco.mjtSolver.mjSOL_CG, Solver.NEWTON: mujoco.mjtSolver.mjSOL_NEWTON}


def _set_options(spec: mujoco.MjSpec, options: SceneOptions, has_flex: bool) -> None:
    if options.integrator not in values(Integrator):
        raise SceneError(f"integrator {options.integrator!r}: choose one of {', '.join(values(Integrator))}")
    if options.solver not in values(Solver):
        raise SceneError(f"solver {options.solver!r}: choose one of {', '.join(values(Solver))}")
    try:
        integrator = resolve_integrator(options.integrator, soft_head=has_flex)
    except ValueError as exc:
        raise SceneError(f"integrator {exc}") from None
    spec.option.timestep = options.timestep_s
    spec.option.integrator = _INTEGRATORS[integrator]
    spec.option.solver = _SOLVERS[Solver(options.solver)]
    spec.option.iterations = options.iterations
    spec.option.tolerance = options.tolerance
    spec.option.gravity = [0, 0, -9.81] if options.gravity else [0, 0, 0]
    _tissue_contact(spec, options)  # the flex's, if the scene has one
    # No mjENBL_ENERGY: with it, C MuJoCo's kinetic-energy sensor copies data.energy before this step
    # computes it, so it reads the previous step's energy, and in an MjData that last ran another
    # trajectory (mujoco.batch's threads, the engine's MjData rounds) that trajectory's: a healthy bite
    # stepped after a blown-up one read 35.7 J and was labelled diverged. Without it the sensor computes
    # the energy itself, at its step (and MuJoCo Warp computes it whenever there is such a sensor).


#: The kinematic spoon is a free body welded to its mocap target: contacts then act on real degrees of
#: freedom (a mocap body against static geometry gives a constraint with no DoF and an arbitrary force),
#: and the weld's give is that of a stiff position-controlled arm with ~1 kg of effective end mass.
SPOON_EFFECTIVE_MASS_KG = 1.0
SPOON_WELD_SOLREF = (0.01, 1.0)


def _mocap_spoon(spec: mujoco.MjSpec, options: SceneOptions) -> None:
    start = {"pos": [0.05, 0, 0], "quat": [0, 0, 0, 1]}
    spec.worldbody.add_body(name=SPOON_TARGET, mocap=True, **start)
    spoon = spec.worldbody.add_body(name=SPOON_BODY, **start)
    spoon.add_freejoint(name="spoon_free")
    _add_spoon(spoon, _spoon(options), SPOON_EFFECTIVE_MASS_KG)
    spoon.gravcomp = 1.0
    weld = spec.add_equality(
        name="spoon_weld", type=mujoco.mjtEq.mjEQ_WELD, name1=SPOON_BODY, name2=SPOON_TARGET
    )
    weld.objtype = mujoco.mjtObj.mjOBJ_BODY
    weld.solref = list(SPOON_WELD_SOLREF)
    # add_equality() starts data at the joint-coupling default (polycoef 0 1 0 0 0), which a weld reads as
    # anchor (0, 1, 0): a weld point 1 m to the side of the spoon, which made the weld ~50x too soft
    # (12 mm lag at 0.1 m/s). Use what the MJCF parser gives a bare <weld>: anchor at the spoon frame,
    # relpose from the reference configuration (spoon and target coincide there), torquescale 1.
    weld.data = [0.0] * 10 + [1.0] + [0.0] * (mujoco.mjNEQDATA - 11)


def _sensor_layout(model: mujoco.MjModel) -> SensorLayout:
    def adr(name: str) -> int:
        return int(model.sensor_adr[model.sensor(name).id])

    return SensorLayout(
        net_adr=adr(NET_SENSOR),
        jaw_adr=adr(JAW_SENSOR),
        tip_pos_adr=adr(TIP_POS_SENSOR),
        kinetic_adr=adr(KINETIC_SENSOR),
        nsensordata=int(model.nsensordata),
    )


def _geom_tissue(model: mujoco.MjModel, spoon_geoms: np.ndarray) -> np.ndarray:
    """Each geom's Tissue as the spoon's partner: skull bits are bone, head bits soft tissue."""
    tissue = np.full(model.ngeom, int(Tissue.NONE), dtype=np.int8)
    collides = model.geom_contype | model.geom_conaffinity
    tissue[(collides & HEAD_BITS) != 0] = int(Tissue.SOFT)
    tissue[(collides & SKULL_BITS) != 0] = int(Tissue.BONE)
    tissue[spoon_geoms] = int(Tissue.NONE)
    return tissue


def readout_spec(model: mujoco.MjModel, head_info: dict, qpos: np.ndarray | None = None) -> ReadoutSpec:
    """What :mod:`mjxbite.readout` needs of ``model``: sensor addresses, contact classes, the surface, and
    the head's lip-zone depth. The surface's rest areas are taken at ``qpos`` (the scene's start
    configuration; qpos0 if None)."""
    if model.nflex > 1:
        raise SceneError(f"a scene has at most one flex (the soft head), this one has {model.nflex}")
    spoon_geoms = np.flatnonzero(model.geom_bodyid == model.body(SPOON_BODY).id).astype(np.int32)
    surface = None
    if model.nflex == 1:
        data = mujoco.MjData(model)
        if qpos is not None:
            data.qpos[:] = qpos
        mujoco.mj_kinematics(model, data)
        mujoco.mj_flex(model, data)
        dim = int(model.flex_dim[0])
        elements = model.flex_elem[: model.flex_elemnum[0] * (dim + 1)].reshape(-1, dim + 1)
        shells = model.flex_shell[: model.flex_shellnum[0] * dim].reshape(-1, dim)
        surface = build_surface_map(shells, elements, data.flexvert_xpos[: model.flex_vertnum[0]].copy())
    return ReadoutSpec(
        sensors=_sensor_layout(model),
        geom_tissue=_geom_tissue(model, spoon_geoms),
        spoon_geoms=spoon_geoms,
        lip_zone_depth_m=float(head_info.get("lip_zone_depth_m", LIP_ZONE_DEPTH_M)),
        surface=surface,
    )


def _compile(spec: mujoco.MjSpec) -> mujoco.MjModel:
    try:
        return compile_model(spec)  # with the head's elastic model, which its MJCF cannot carry
    except ValueError as exc:
        raise SceneError(f"the scene does not compile: {exc}") from exc


def _compile_with_jaw(
    spec: mujoco.MjSpec, cap_nm: float | None
) -> tuple[mujoco.MjModel, JawTorqueLaw | None]:
    """Compile ``spec``, its jaw a torque motor (with its law) when ``cap_nm`` is given."""
    kp = None if cap_nm is None else _torque_jaw(spec, cap_nm)
    model = _compile(spec)
    if kp is None:
        return model, None
    return model, JawTorqueLaw(kp, float(cap_nm), int(model.jnt_qposadr[model.joint("jaw").id]))


def _finish(
    tier: str, spec: mujoco.MjSpec, head_info: dict, options: SceneOptions, cap_nm: float | None, **kw
) -> Scene:
    _add_sensors(spec, options, has_jaw=True)
    model, law = _compile_with_jaw(spec, cap_nm)
    mocap = int(model.body_mocapid[model.body(SPOON_TARGET).id])
    return Scene(
        tier=tier,
        model=model,
        head_info=head_info,
        options=options,
        jaw_actuator=model.actuator("jaw").id,
        mocap_id=mocap if mocap >= 0 else None,
        xml=spec.to_xml(),
        readout=readout_spec(model, head_info),
        jaw_law=law,
        **kw,
    )


def _tissue_contact(spec: mujoco.MjSpec, options: SceneOptions) -> None:
    """The spoon-tissue contact's own softness (solref, solimp) on the flex, made its contacts' by priority.

    A MuJoCo contact is a soft constraint: time constant ``solref[0]``, and an impedance d (solimp's
    dmin..dmax over the penetration width) that leaves a share (1 - d) / d of each contact row's force to
    regularisation. MuJoCo Warp merges flex contacts within 1 mm of each other where C MuJoCo keeps each
    (geom, element) pair's (about twice as many rows for the same touch), so the fewer rows of MuJoCo Warp
    give way more, by up to that share: an impedance near 1 makes the two engines' forces agree
    (docs/equivalence.md). Priority hands the flex's solref and solimp to its contacts unmixed; its
    friction, 0.5, is what the larger of the two frictions gave before.
    """
    for flex in spec.flexes:
        flex.priority = 1
        flex.solref = [options.tissue_contact_timeconst_s, 1.0]
        flex.solimp = [
            options.tissue_contact_dmin,
            options.tissue_contact_dmax,
            TISSUE_CONTACT_WIDTH_M,
            0.5,
            2.0,
        ]


def _build_mocap(head: BuiltHead, options: SceneOptions, cap_nm: float | None) -> Scene:
    spec = head.spec()
    _set_options(spec, options, has_flex=True)
    _mocap_spoon(spec, options)
    return _finish("mocap", spec, head.info, options, cap_nm, head_xml=head.xml)


def _build_arm(head: BuiltHead, options: SceneOptions, cap_nm: float | None) -> Scene:
    from mjxbite.robot import build_arm_spec, get_robot
    from mjxbite.robot.description import actuator_ids, joint_qpos_adr
    from mjxbite.robot.ik import home_configuration

    desc = get_robot(options.robot)
    spec = head.spec()
    _set_options(spec, options, has_flex=True)
    arm = build_arm_spec(desc)
    frame = spec.worldbody.add_frame(pos=list(ARM_BASE_POS), quat=[0, 0, 0, 1])  # base faces -x
    spec.attach(arm, frame=frame, prefix="arm_")
    # The spoon is built straight into the flange's body (not attached as a second spec: that would
    # need an empty prefix, which MuJoCo warns about, and the sensors and engines look the spoon up by
    # its own name). Spoon +x (handle -> tip) along the flange's +z, bowl up along flange +x.
    flange = spec.site("arm_flange")
    shape = _spoon(options)
    offset = np.array([0.0, 0.0, shape.length_m])
    flange_quat = np.asarray(flange.quat, dtype=np.float64)
    pos, quat = np.zeros(3), np.zeros(4)
    mujoco.mju_rotVecQuat(pos, offset, flange_quat)
    mujoco.mju_mulQuat(quat, flange_quat, np.asarray(_quat_x_to_z(), dtype=np.float64))
    spoon = flange.parent.add_body(name=SPOON_BODY, pos=list(np.asarray(flange.pos) + pos), quat=list(quat))
    _add_spoon(spoon, shape, shape.mass_kg)
    spoon.gravcomp = 1.0  # the arm controller knows its payload
    _add_sensors(spec, options, has_jaw=True)
    model, law = _compile_with_jaw(spec, cap_nm)
    qadr = joint_qpos_adr(model, desc, prefix="arm_")
    acts = actuator_ids(model, desc, prefix="arm_")
    home_pos, home_quat = _home_pose()
    q, pos_err, _ = home_configuration(model, SPOON_SITE, home_pos, home_quat)
    if pos_err > 1e-3:
        raise SceneError(
            f"robot {options.robot!r} cannot reach the start pose (error {pos_err * 1000:.1f} mm)"
        )
    init = model.qpos0.copy()
    init[qadr] = q
    return Scene(
        tier="arm",
        model=model,
        head_info=head.info,
        head_xml=head.xml,
        options=options,
        jaw_actuator=model.actuator("jaw").id,
        mocap_id=None,
        arm_actuators=acts,
        arm_qpos_adr=qadr,
        init_qpos=init,
        xml=spec.to_xml(),
        readout=readout_spec(model, head.info, init),
        jaw_law=law,
    )


def _quat_x_to_z() -> list[float]:
    # Rotation taking +x to +z and +z to -x: -90 deg about y.
    return [math.cos(-math.pi / 4), 0.0, math.sin(-math.pi / 4), 0.0]


def _home_pose() -> tuple[np.ndarray, np.ndarray]:
    from mjxbite.trajectory import BiteParameters, TrajectoryTiming, plan_batch

    plan = plan_batch([BiteParameters(90, 50, 90, 0)], TrajectoryTiming(), 0.01)
    return plan.spoon_pos[0, 0], plan.spoon_quat[0, 0]


def _build_rigid(head: BuiltHead, options: SceneOptions, cap_nm: float | None) -> Scene:
    from mjxbite.head.rigid import rigid_head_spec

    spec = rigid_head_spec(head.info)
    _set_options(spec, options, has_flex=False)
    _mocap_spoon(spec, options)
    scene = _finish("rigid", spec, head.info, options, cap_nm, head_xml=head.xml)
    scene.contact_sensor_model = contact_sensor_model(spec, scene.model, scene.readout, CONTACT_SENSOR_SLOTS)
    return scene


#: Tier registry: name -> builder (head, options, the closed-loop jaw's torque cap or None). A new tier is
#: a new entry, not a new branch.
TIERS: dict[str, Callable[[BuiltHead, SceneOptions, float | None], Scene]] = {
    "mocap": _build_mocap,
    "arm": _build_arm,
    "rigid": _build_rigid,
}


def build_scene(
    head: BuiltHead, options: SceneOptions | None = None, jaw_torque_cap_nm: float | None = None
) -> Scene:
    """Compile the scene of ``options.tier`` around ``head``.

    ``jaw_torque_cap_nm`` (a closed-loop bite's ``timing.jaw_torque_cap_nm``) makes the jaw a torque
    motor that the engine drives (:class:`JawTorqueLaw`); None keeps the head's position servo.
    """
    options = options or SceneOptions()
    if options.tier not in TIERS:
        raise SceneError(f"unknown tier {options.tier!r}: choose one of {sorted(TIERS)}")
    return TIERS[options.tier](head, options, jaw_torque_cap_nm)


@dataclass(frozen=True)
class Controls:
    """Per-step arrays an engine feeds to the model: ctrl (B, T, nu), spoon mocap pose or None.

    ``ctrl_reverse`` (B, T, nu): the ctrl of a clock that runs backwards (a backed-off entry,
    ``bite_loop.reversing``), on the arm tier under ``force_limit = "back_off"``: the arm's servo targets
    of the plan run backwards (``robot.control.servo_targets(reverse=True)``: aiming at the previous
    step, the velocity feed-forward reversed), every other column ctrl's. None: ctrl serves both ways
    (a mocap spoon's pose is its own target, whichever way the clock runs).
    """

    ctrl: np.ndarray
    mocap_pos: np.ndarray | None
    mocap_quat: np.ndarray | None
    ctrl_reverse: np.ndarray | None = None

    @property
    def nstep(self) -> int:
        return self.ctrl.shape[1]

    @property
    def batch_size(self) -> int:
        return self.ctrl.shape[0]


def controls_for(scene: Scene, plan: TrajectoryBatch) -> Controls:
    """Turn a trajectory plan into the per-step inputs of this scene's tier."""
    model = scene.model
    batch, nstep = plan.spoon_pos.shape[:2]
    ctrl = np.zeros((batch, nstep, model.nu))
    ctrl[:, :, scene.jaw_actuator] = plan.jaw_target_rad
    if scene.mocap_id is not None:
        return Controls(ctrl, plan.spoon_pos.astype(np.float64), plan.spoon_quat.astype(np.float64))
    from mjxbite.robot import get_robot
    from mjxbite.robot.control import servo_targets
    from mjxbite.robot.ik import solve_batch

    data = mujoco.MjData(model)
    data.qpos[:] = scene.init_qpos
    q, _, _ = solve_batch(
        model,
        data,
        SPOON_SITE,
        plan.spoon_pos,
        plan.spoon_quat,
        scene.init_qpos[scene.arm_qpos_adr],
        stride=10,
    )
    desc = get_robot(scene.options.robot)
    ctrl[:, :, scene.arm_actuators] = servo_targets(q, plan.dt, desc)
    if plan.timing.force_limit != ForceLimit.BACK_OFF:
        return Controls(ctrl, None, None)
    ctrl_reverse = ctrl.copy()
    ctrl_reverse[:, :, scene.arm_actuators] = servo_targets(q, plan.dt, desc, reverse=True)
    return Controls(ctrl, None, None, ctrl_reverse)


def head_from_config(cfg: SweepConfig) -> BuiltHead:
    """The config's head (shipped, cached or a built folder), skinned again and refined at the lips if
    the config says so, with the config's element energy, material and tendons."""
    from mjxbite.head.build import HeadOptions, SoftMaterial, default_head, load_head, with_elastic_model
    from mjxbite.head.material import with_material
    from mjxbite.head.refine import refined_head
    from mjxbite.head.reskin import reskinned_head
    from mjxbite.head.shipped import shipped_head
    from mjxbite.head.skinning import TendonMaterial

    hc = cfg.head
    options = HeadOptions(vertices=hc.vertices, mouth=hc.mouth_refinement())
    # A procedural build keeps its own rule (HeadOptions.skinning) unless the config ties it again.
    rule = options.skinning if hc.skinning == "built" else SkinningRule(hc.skinning)
    # A shipped recipe is the committed folder, the same head on every machine (a new build would be
    # another fTetWild mesh); a cavity refinement asked for on top of it refines that folder on.
    head = shipped_head(options, rule, hc.lip_max_edge_mm) if hc.source == "default" else None
    refinements = hc.refinements(shipped=head is not None)
    if head is None:
        head = default_head(options) if hc.source == "default" else load_head(hc.source)
        if hc.skinning != "built" and head.info.get("skinning", SkinningRule.CONTACTS) != hc.skinning:
            head = reskinned_head(head, rule)
    for max_edge_m, depth_m in refinements:
        head = refined_head(head, max_edge_m=max_edge_m, depth_m=depth_m)
    if hc.elastic_model != "built":
        head = with_elastic_model(head, ElasticModel(hc.elastic_model))
    young, poisson = hc.effective_material()
    built = head.info["material"].get("mass_distribution", SoftMaterial.mass_distribution)
    material = SoftMaterial(
        young_pa=young,
        poisson=poisson,
        mass_kg=hc.mass_kg,
        damping=SoftMaterial.damping,
        mass_distribution=built if hc.mass_distribution == "built" else hc.mass_distribution,
    )
    tendon = TendonMaterial(
        hc.tendon_stiffness, hc.tendon_damping, hc.tendon_max_stretch_m, hc.tendon_normalisation
    )
    return with_material(head, material, tendon)


def scene_from_config(cfg: SweepConfig, head: BuiltHead | None = None) -> Scene:
    """Config -> head (``head_from_config``, unless ``head`` is given) -> compiled scene.

    Give ``head`` where the scene must be another process's exactly (a Ray actor): a head that is not
    the shipped one is built per machine, and fTetWild differs every build.
    """
    head = head_from_config(cfg) if head is None else head
    # SceneConfig's fields are SceneOptions' (tests/test_scene.py holds them together).
    options = SceneOptions(**dataclasses.asdict(cfg.scene))
    timing = cfg.timing.to_timing()
    return build_scene(head, options, timing.jaw_torque_cap_nm if timing.closed_loop else None)
