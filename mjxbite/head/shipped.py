"""The heads mjxbite ships built (``assets/heads/<folder>``), one registry entry per build recipe.

fTetWild differs every build, so a procedural head built on two machines is two heads. A recipe that is
shipped is therefore not built at all: :func:`shipped_head` gives the committed folder, the same on every
machine, whenever a config asks for that recipe (``mjxbite.scene.head_from_config``). A recipe is the
build's :class:`~mjxbite.head.build.HeadOptions` and what is done to the build afterwards (the skinning
rule it is tied by, the lips' refinement); the element energy, material and tendons are set on any head
at load and are not part of it.
"""

from __future__ import annotations

from dataclasses import dataclass

from mjxbite.head.build import BuiltHead, HeadOptions, load_head
from mjxbite.head.tetra import MouthRefinement
from mjxbite.resources import shipped_head_dir
from mjxbite.types import SkinningRule

__all__ = ["SHIPPED_HEADS", "ShippedHead", "shipped_head"]


@dataclass(frozen=True)
class ShippedHead:
    """One committed head folder and the recipe it is the build of."""

    folder: str  # under assets/heads
    options: HeadOptions  # the procedural build
    skinning: SkinningRule = SkinningRule.CONTACTS  # tied again by this rule after the build
    lip_max_edge_mm: float = 0.0  # then refined at the lips to this edge length (0: not refined)

    def matches(self, options: HeadOptions, skinning: SkinningRule, lip_max_edge_mm: float) -> bool:
        """Whether a head built with ``options``, tied by ``skinning`` and refined at the lips to
        ``lip_max_edge_mm`` is this recipe."""
        return (self.options, self.skinning, self.lip_max_edge_mm) == (options, skinning, lip_max_edge_mm)


#: The shipped heads, by folder. ``default``: the paper's 342-vertex target (366 built), the paper's
#: contacts skinning. ``reference``: docs/convergence.md's force recipe, graded (1600 vertices, the mouth
#: within 75 mm as a 3000-vertex surface), tied by footprint, the lips refined to 7 mm (3,944 built),
#: whose three-bite soft impulse moved 1% on refining the lips to 5 mm.
SHIPPED_HEADS: dict[str, ShippedHead] = {
    head.folder: head
    for head in (
        ShippedHead("default", HeadOptions()),
        ShippedHead(
            "reference",
            HeadOptions(vertices=1600, mouth=MouthRefinement(3000, 0.075)),
            SkinningRule.FOOTPRINT,
            7.0,
        ),
    )
}


def shipped_head(
    options: HeadOptions,
    skinning: SkinningRule = SkinningRule.CONTACTS,
    lip_max_edge_mm: float = 0.0,
) -> BuiltHead | None:
    """The committed head of this recipe, or None where none is shipped (build it then)."""
    for head in SHIPPED_HEADS.values():
        folder = shipped_head_dir(head.folder)
        if head.matches(options, skinning, lip_max_edge_mm) and (folder / "head.json").is_file():
            return load_head(folder)
    return None
