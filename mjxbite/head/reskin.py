"""Skin a built head again by another rule, same mesh: ``python -m mjxbite.head reskin DIR --out OUT
--skinning footprint``.

fTetWild differs every build, so comparing skinning rules on one build (or the builds of one recipe
under both rules) needs the mesh kept and only the ties made again: the skin tendons and their sites
are removed, the bones (teeth apart: they never touch the flex) put back in contact with it, and
``build.skin`` ties them by the rule asked for. The neck ties are found again from the head's surface
(``surface.stl``), or from the tet mesh's boundary where a folder has none.
"""

from __future__ import annotations

import hashlib
import re
from pathlib import Path

import mujoco
import trimesh

from mjxbite import __version__
from mjxbite.head.build import (
    HEAD_BITS,
    SKULL_BITS,
    BuiltHead,
    HeadError,
    HeadOptions,
    cached_head,
    load_head,
    neck_cut_normal,
    neck_cut_vertices,
    skin,
)
from mjxbite.head.refine import tet_mesh_of
from mjxbite.head.skinning import TendonMaterial
from mjxbite.types import SkinningRule

__all__ = ["reskin_folder", "reskin_head", "reskinned_head"]


def reskin_head(head: BuiltHead, rule: SkinningRule, *, surface: trimesh.Trimesh | None = None) -> BuiltHead:
    """``head`` with its skin tendons made again by ``rule`` (module docstring); ``head.json`` records
    the rule, the new counts and ``reskinned_from`` (the rule it was built with)."""
    rule = SkinningRule(rule)
    # Out of the MJCF text, not with MjSpec.delete: that takes 20 s for a 1,600-vertex head's 1,800 items.
    xml = re.sub(r'\s*<spatial name="skin_\d+".*?</spatial>', "", head.xml, flags=re.S)
    xml = re.sub(r'\s*<site name="(?:skin|anchor)_\d+"[^>]*/>', "", xml)
    spec = mujoco.MjSpec.from_string(re.sub(r"\s*<tendon>\s*</tendon>", "", xml))
    tets = tet_mesh_of(spec)
    teeth = {name for tooth in head.info.get("teeth", []) for name in tooth["geoms"]}
    bones = [
        g for g in spec.geoms if g.parent.name in ("skull", "mandible") and g.name not in teeth and g.name
    ]
    for geom in bones:
        geom.contype = geom.conaffinity = HEAD_BITS
    model = spec.compile()
    material = TendonMaterial(**head.info["tendon"])
    options = HeadOptions(
        tendon=material, skinning=rule, max_tie_compression=head.info.get("max_tie_compression")
    )
    boundary = surface if surface is not None else trimesh.Trimesh(tets.vertices, tets.boundary_faces())
    neck = neck_cut_vertices(tets, options.neck_anchor_m, neck_cut_normal(boundary))
    ties = skin(spec, model, tets, [model.geom(g.name).id for g in bones], neck, options)
    for geom in bones:
        geom.contype = geom.conaffinity = SKULL_BITS
    info = {k: v for k, v in head.info.items() if k not in ("skinning", "footprint_area_m2", "ties_released")}
    info.update(ties.info(options))
    info.update(
        ntendon=sum(1 for t in spec.tendons if t.name.startswith("skin_")),
        ntendon_mandible=ties.mandible_ties,
        nneck_anchors=ties.neck_ties,
        nskull_contacts=ties.contacts,
        reskinned_from=head.info.get("skinning", str(SkinningRule.CONTACTS)),
    )
    return BuiltHead(spec.to_xml(), info, head.surface)


def reskin_folder(folder: str | Path, rule: SkinningRule) -> BuiltHead:
    """The head folder ``folder`` skinned again by ``rule``, its neck found from its ``surface.stl``."""
    head = load_head(folder)
    path = Path(folder) / "surface.stl"
    try:
        surface = trimesh.load_mesh(path) if path.is_file() else None
    except ValueError as exc:
        raise HeadError(
            f"{path}: not a readable STL ({exc}); remove it to use the tet mesh's boundary"
        ) from exc
    return reskin_head(head, rule, surface=surface)


def reskinned_head(head: BuiltHead, rule: SkinningRule) -> BuiltHead:
    """``reskin_head(head, rule)``, made once per head and rule and kept in mjxbite's cache (a sweep's config,
    ``head.skinning``, names the rule; the neck is found from the tet mesh's boundary)."""
    key = hashlib.sha256(f"{__version__}|{rule}|{head.xml}".encode()).hexdigest()[:16]
    return cached_head(f"reskinned-{key}", lambda: reskin_head(head, rule))
