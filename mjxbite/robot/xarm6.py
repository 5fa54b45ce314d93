"""UFACTORY xArm-6 as an :class:`~mjxbite.robot.description.ArmDescription`.

Kinematics (joint origins, axes), inertials (mass, COM, full inertia tensor about the COM), joint ranges,
joint damping/friction and torque limits are the manufacturer's published numbers from UFACTORY's
``xarm6.urdf`` (xarm_ros, BSD-3-Clause, Copyright UFACTORY). The URDF's ``rpy="-1.5708 0 0"`` origins are
kept as published (1.5708, not pi/2), so forward kinematics matches UFACTORY's MJCF conversion.

Not published, chosen here (see docs/robot.md): the servo gains ``kp``/``kv``, the ``armature``
(reflected rotor inertia, a rough estimate) and the collision/visual primitives (coarse capsules and boxes
fitted to the mesh bounding boxes). Mesh files are not part of this package: pass ``mesh_dir`` to
:func:`~mjxbite.robot.description.build_arm_spec` to add them as visual-only geoms.
"""

from __future__ import annotations

from mjxbite.robot.description import ArmDescription, Inertial, Joint, Link, Primitive, quat_from_rpy

_WHITE = (0.95, 0.95, 0.95, 1.0)
_SILVER = (0.753, 0.753, 0.753, 1.0)

# URDF writes inertia as ixx ixy ixz iyy iyz izz; MuJoCo's fullinertia is ixx iyy izz ixy ixz iyz.


def _urdf_inertia(ixx: float, ixy: float, ixz: float, iyy: float, iyz: float, izz: float):
    return (ixx, iyy, izz, ixy, ixz, iyz)


# Position-servo gains per joint size (N m/rad, N m s/rad) and armature (kg m^2); see docs/robot.md.
_KP_LARGE, _KV_LARGE = 2000.0, 40.0  # joints 1, 2 (50 N m motors)
_KP_MEDIUM, _KV_MEDIUM = 1500.0, 30.0  # joints 3, 4, 5 (32 N m motors)
_KP_SMALL, _KV_SMALL = 800.0, 16.0  # joint 6 (20 N m motor)
_ARM_LARGE, _ARM_MEDIUM, _ARM_SMALL = 0.05, 0.03, 0.02

_DAMPING = 1.0  # URDF <dynamics damping="1.0" friction="1.0"/>
_FRICTION = 1.0


def _joint(name, lower, upper, effort, kp, kv, armature) -> Joint:
    return Joint(
        name=name,
        range=(lower, upper),
        torque_limit=effort,
        kp=kp,
        kv=kv,
        axis=(0.0, 0.0, 1.0),
        armature=armature,
        damping=_DAMPING,
        frictionloss=_FRICTION,
    )


_TWO_PI = 6.283185307179586

XARM6 = ArmDescription(
    name="xarm6",
    flange_body="link6",
    # The flange (tool mounting face) is link6's origin: at q = 0 it sits 0.207 m in front of and
    # 0.112 m above the base, +z pointing down.
    flange_pos=(0.0, 0.0, 0.0),
    flange_quat=(1.0, 0.0, 0.0, 0.0),
    # Elbow-up seed, flange forward and level-ish, ~0.3 m in front of the base.
    home_qpos=(0.0, -0.6, -0.9, 0.0, 1.5, 0.0),
    source="UFACTORY xarm_ros xarm6.urdf (BSD-3-Clause); numbers only, no meshes",
    links=(
        Link(
            name="link_base",
            inertial=Inertial(
                mass=2.7,
                com=(0.0, 0.0, 0.09103),
                fullinertia=_urdf_inertia(0.00494875, -3.5e-06, 1.25e-05, 0.00494174, 1.67e-06, 0.002219),
            ),
            primitives=(
                Primitive("capsule", (0.063,), fromto=(0.0, 0.0, 0.063, 0.0, 0.0, 0.092), rgba=_WHITE),
            ),
            meshes=("link_base.stl",),
        ),
        Link(
            name="link1",
            pos=(0.0, 0.0, 0.267),
            quat=quat_from_rpy(0.0, 0.0, 0.0),
            joint=_joint("joint1", -_TWO_PI, _TWO_PI, 50.0, _KP_LARGE, _KV_LARGE, _ARM_LARGE),
            inertial=Inertial(
                mass=2.3814,
                com=(0.00022, 0.02951, -0.0124),
                fullinertia=_urdf_inertia(
                    0.0058562, -1.79e-05, 3.55e-06, 0.0050316, -0.000888336, 0.003536652
                ),
            ),
            primitives=(
                Primitive("capsule", (0.048,), fromto=(0.0, 0.0, -0.064, 0.0, 0.0, 0.0), rgba=_WHITE),
                Primitive("capsule", (0.048,), fromto=(0.0, 0.0, 0.0, 0.0, 0.027, 0.0), rgba=_WHITE),
            ),
            meshes=("link1.stl",),
        ),
        Link(
            name="link2",
            quat=quat_from_rpy(-1.5708, 0.0, 0.0),
            joint=_joint("joint2", -2.059, 2.0944, 50.0, _KP_LARGE, _KV_LARGE, _ARM_LARGE),
            inertial=Inertial(
                mass=2.2675,
                com=(0.03881, -0.22783, 0.03496),
                fullinertia=_urdf_inertia(0.028315776, 0.005, 0.00066546, 0.0058, -0.0045741, 0.0273447),
            ),
            primitives=(
                Primitive("capsule", (0.046,), fromto=(0.0, 0.0, 0.035, 0.0535, -0.2845, 0.035), rgba=_WHITE),
            ),
            meshes=("link2.stl",),
        ),
        Link(
            name="link3",
            pos=(0.0535, -0.2845, 0.0),
            quat=quat_from_rpy(0.0, 0.0, 0.0),
            joint=_joint("joint3", -3.927, 0.19198, 32.0, _KP_MEDIUM, _KV_MEDIUM, _ARM_MEDIUM),
            inertial=Inertial(
                mass=1.875,
                com=(0.07041, 0.11631, 0.0107),
                fullinertia=_urdf_inertia(
                    0.0063483, -0.0015397, 0.00096858, 0.00379758, 0.00186567, 0.00595768
                ),
            ),
            primitives=(
                Primitive("capsule", (0.042,), fromto=(0.0, 0.0, 0.0, 0.0, 0.0, 0.065), rgba=_WHITE),
                Primitive("capsule", (0.042,), fromto=(0.03, 0.03, 0.0, 0.0775, 0.13, 0.0), rgba=_WHITE),
            ),
            meshes=("link3.stl",),
        ),
        Link(
            name="link4",
            pos=(0.0775, 0.3425, 0.0),
            quat=quat_from_rpy(-1.5708, 0.0, 0.0),
            joint=_joint("joint4", -_TWO_PI, _TWO_PI, 32.0, _KP_MEDIUM, _KV_MEDIUM, _ARM_MEDIUM),
            inertial=Inertial(
                mass=1.3192,
                com=(-0.00018, 0.01798, -0.02291),
                fullinertia=_urdf_inertia(
                    0.004896, -6.925e-06, -1.418e-05, 0.00445694, -0.00023186, 0.00134332
                ),
            ),
            primitives=(
                Primitive("capsule", (0.042,), fromto=(0.0, 0.0, -0.13, 0.0, 0.0, 0.0), rgba=_WHITE),
                Primitive("capsule", (0.042,), fromto=(0.0, 0.0, 0.0, 0.0, 0.044, 0.0), rgba=_WHITE),
            ),
            meshes=("link4.stl",),
        ),
        Link(
            name="link5",
            quat=quat_from_rpy(1.5708, 0.0, 0.0),
            joint=_joint("joint5", -1.69297, 3.141592653589793, 32.0, _KP_MEDIUM, _KV_MEDIUM, _ARM_MEDIUM),
            inertial=Inertial(
                mass=1.33854,
                com=(0.0651, 0.03096, 0.00315),
                fullinertia=_urdf_inertia(
                    0.00146378, -0.000450624, 0.000284306, 0.00184192, 0.000130866, 0.002333524
                ),
            ),
            primitives=(
                Primitive("capsule", (0.0375,), fromto=(0.0, 0.0, 0.0, 0.076, 0.03, 0.0), rgba=_WHITE),
            ),
            meshes=("link5.stl",),
        ),
        Link(
            name="link6",
            pos=(0.076, 0.097, 0.0),
            quat=quat_from_rpy(-1.5708, 0.0, 0.0),
            joint=_joint("joint6", -_TWO_PI, _TWO_PI, 20.0, _KP_SMALL, _KV_SMALL, _ARM_SMALL),
            inertial=Inertial(
                mass=0.17,
                com=(0.0, -0.00677, -0.01098),
                fullinertia=_urdf_inertia(9.3e-05, -0.0, -0.0, 5.87e-05, -3.6e-06, 0.000132),
            ),
            primitives=(Primitive("box", (0.037, 0.037, 0.014), pos=(0.0, 0.0, -0.014), rgba=_SILVER),),
            meshes=("link6.stl",),
            mesh_rgba=_SILVER,
        ),
    ),
)
