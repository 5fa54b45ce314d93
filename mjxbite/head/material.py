"""Change a built head's material and tendons without re-meshing.

Young's modulus, Poisson's ratio, mass and tendon viscoelasticity do not move a single vertex, so a
material study reuses the head's mesh and skinning map (same contacts, same tendons) and only edits the
spec: one mesh per resolution, any number of materials.
"""

from __future__ import annotations

from dataclasses import asdict

import mujoco

from mjxbite.head.build import FLEX_NAME, BuiltHead, SoftMaterial
from mjxbite.head.mass import set_vertex_masses
from mjxbite.head.skinning import TendonMaterial, set_tendon_material

__all__ = ["apply_material", "with_material"]


def apply_material(spec: mujoco.MjSpec, material: SoftMaterial, tendon: TendonMaterial) -> None:
    """Set the flex material, share ``material.mass_kg`` among the vertices, set every skin tendon
    (``TendonMaterial.normalisation`` says how the tendons of each bone share its stiffness)."""
    flex = spec.flex(FLEX_NAME)
    flex.young = material.young_pa
    flex.poisson = material.poisson
    flex.damping = material.damping
    set_vertex_masses(spec, FLEX_NAME, material.mass_kg, material.mass_distribution)
    set_tendon_material(spec, tendon)


def with_material(head: BuiltHead, material: SoftMaterial, tendon: TendonMaterial) -> BuiltHead:
    """A copy of ``head`` with another material and tendon set (same mesh, same skinning)."""
    spec = head.spec()
    apply_material(spec, material, tendon)
    info = {**head.info, "material": asdict(material), "tendon": asdict(tendon)}
    return BuiltHead(spec.to_xml(), info, head.surface, head.tets)
