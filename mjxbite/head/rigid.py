"""A rigid head proxy for the ``rigid`` tier: lips, palate, cheeks, tongue and chin as boxes and capsules.

No flex, so MJX-JAX can run it; soft contact parameters (solref) stand in for the tissue's compliance.
It shares the soft head's mouth frame, cavity depth and jaw hinge, so the same trajectories drive it.
"""

from __future__ import annotations

import math

import mujoco

from mjxbite.head.build import HEAD_BITS
from mjxbite.head.skull import JawActuator, SkullShape

__all__ = ["RIGID_JAW", "rigid_head_spec"]

#: A rigid mouth has no tissue to deform, so a gentle servo gives bite forces of the order of the
#: soft head's (tens of N at the lips) instead of squeezing the spoon with the full closing torque.
RIGID_JAW = JawActuator(kp_nm_per_rad=5.0, kv_nms_per_rad=0.2, torque_limit_nm=2.0)
#: Contact time constant and damping ratio: a compliant contact, ~ a few mm of give under tens of N.
TISSUE_SOLREF = (0.01, 1.0)


def _box(body: mujoco.MjsBody, name: str, half: tuple, pos: tuple) -> None:
    body.add_geom(
        name=name,
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=list(half),
        pos=list(pos),
        contype=HEAD_BITS,
        conaffinity=HEAD_BITS,
        solref=list(TISSUE_SOLREF),
        mass=1e-3,
        rgba=[0.92, 0.74, 0.64, 0.6],
    )


def _lip(body: mujoco.MjsBody, name: str, x: float, z: float, half_width: float) -> None:
    body.add_geom(
        name=name,
        type=mujoco.mjtGeom.mjGEOM_CAPSULE,
        size=[0.008, 0, 0],
        fromto=[x, -half_width, z, x, half_width, z],
        contype=HEAD_BITS,
        conaffinity=HEAD_BITS,
        solref=list(TISSUE_SOLREF),
        mass=1e-3,
        rgba=[0.85, 0.45, 0.45, 0.8],
    )


def rigid_head_spec(head_info: dict) -> mujoco.MjSpec:
    """An MjSpec with body ``skull`` (fixed) and ``mandible`` (hinge ``jaw``, servo ``jaw``)."""
    depth = head_info["cavity_depth_mm"] / 1000.0
    rest = math.radians(head_info["rest_jaw_deg"])
    spec = mujoco.MjSpec()
    spec.compiler.degree = False
    spec.modelname = "mjxbite_rigid_head"
    skull = spec.worldbody.add_body(name="skull")
    half_w, half_h = 0.025, 0.018  # cavity half width and half height at the rest opening
    _lip(skull, "upper_lip", -0.004, half_h + 0.006, 0.022)
    _box(skull, "face_upper", (0.04, 0.06, 0.05), (-0.036, 0.0, half_h + 0.064))
    _box(skull, "palate", (depth / 2, half_w + 0.005, 0.01), (-depth / 2, 0.0, half_h + 0.01))
    for side, sign in (("l", 1.0), ("r", -1.0)):
        _box(skull, f"cheek_{side}", (depth / 2, 0.01, 0.03), (-depth / 2, sign * (half_w + 0.01), 0.0))
    _box(skull, "throat", (0.01, half_w + 0.01, 0.03), (-depth - 0.01, 0.0, 0.0))

    tmj = SkullShape().tmj_pos_m
    mandible = skull.add_body(name="mandible", pos=list(tmj))
    mandible.add_joint(
        name="jaw",
        type=mujoco.mjtJoint.mjJNT_HINGE,
        axis=[0, 1, 0],
        ref=rest,
        range=[0.0, math.radians(RIGID_JAW.max_opening_deg)],
        limited=mujoco.mjtLimited.mjLIMITED_TRUE,
        armature=RIGID_JAW.armature_kgm2,
        damping=RIGID_JAW.damping_nms_per_rad,
    )
    tx, _, tz = tmj

    def rel(x: float, z: float) -> tuple[float, float]:
        return x - tx, z - tz

    lx, lz = rel(-0.004, -half_h - 0.006)
    _lip(mandible, "lower_lip", lx, lz, 0.022)
    fx, fz = rel(-depth / 2, -half_h - 0.01)
    _box(mandible, "tongue", (depth / 2, half_w, 0.01), (fx, 0.0, fz))
    cx, cz = rel(-0.036, -half_h - 0.05)
    _box(mandible, "chin", (0.04, 0.05, 0.035), (cx, 0.0, cz))

    # The skull has no joint, so MuJoCo's parent filter (which spares the world) does not separate it
    # from its child: exclude the pair explicitly, or the jaw would jam against the upper skull.
    spec.add_exclude(bodyname1="skull", bodyname2="mandible")
    act = spec.add_actuator(name="jaw", target="jaw", trntype=mujoco.mjtTrn.mjTRN_JOINT)
    act.set_to_position(kp=RIGID_JAW.kp_nm_per_rad, kv=RIGID_JAW.kv_nms_per_rad)
    act.ctrlrange = [0.0, math.radians(RIGID_JAW.max_opening_deg)]
    act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
    act.forcerange = [-RIGID_JAW.torque_limit_nm, RIGID_JAW.torque_limit_nm]
    act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
    return spec
