"""The soft-body head: surface -> tetrahedra -> flexcomp, rigid skull + actuated mandible, tendon skinning.

See ``docs/head-model.md``. ``default_head()`` is the shipped head; ``python -m mjxbite.head`` builds and
checks others.
"""

from mjxbite.head.build import (
    FLEX_NAME,
    SHIPPED_DEFAULT_DIR,
    BuiltHead,
    HeadError,
    HeadOptions,
    SoftMaterial,
    build_head,
    default_head,
    load_head,
    write_head,
)
from mjxbite.head.check import MAX_REST_SAG_M, MIN_LIP_OPENING_M, HeadCheck, check_head, lip_gap_m
from mjxbite.head.skinning import (
    SkinningError,
    TendonMaterial,
    detect_skull_contacts,
    injective_nearest,
    proximity_order,
)
from mjxbite.head.skull import JawActuator, SkullPart, SkullShape, fit_skull, head_dimensions
from mjxbite.head.skullmesh import SkullError, SkullFit, SkullMeshes, fit_skull_meshes
from mjxbite.head.surface import (
    CavityShape,
    HeadShape,
    HeadSurface,
    SurfaceError,
    cavity_depth_m,
    load_surface,
    procedural_head,
)
from mjxbite.head.tetra import MIN_VERTICES, TetError, TetMesh, TetQuality, tet_quality, tetrahedralize

__all__ = [
    "FLEX_NAME",
    "MAX_REST_SAG_M",
    "MIN_LIP_OPENING_M",
    "MIN_VERTICES",
    "SHIPPED_DEFAULT_DIR",
    "BuiltHead",
    "CavityShape",
    "HeadCheck",
    "HeadError",
    "HeadOptions",
    "HeadShape",
    "HeadSurface",
    "JawActuator",
    "SkinningError",
    "SkullError",
    "SkullFit",
    "SkullMeshes",
    "SkullPart",
    "SkullShape",
    "SoftMaterial",
    "SurfaceError",
    "TendonMaterial",
    "TetError",
    "TetMesh",
    "TetQuality",
    "build_head",
    "cavity_depth_m",
    "check_head",
    "default_head",
    "detect_skull_contacts",
    "fit_skull",
    "fit_skull_meshes",
    "head_dimensions",
    "injective_nearest",
    "proximity_order",
    "lip_gap_m",
    "load_head",
    "load_surface",
    "procedural_head",
    "tet_quality",
    "tetrahedralize",
    "write_head",
]
