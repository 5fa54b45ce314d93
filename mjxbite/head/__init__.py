"""The soft-body head: surface -> tetrahedra -> flexcomp, rigid skull + actuated mandible, tendon skinning.

See ``docs/head-model.md``. ``default_head()`` is the shipped head; ``python -m mjxbite.head`` builds and
checks others.
"""

from __future__ import annotations

import importlib
from typing import Any

# The names below are loaded on first use (PEP 562), so that importing one submodule, e.g. the
# MuJoCo-free mjxbite.head.mass that mjxbite.config reads, does not import MuJoCo through head.build.
_EXPORTS: dict[str, tuple[str, ...]] = {
    "build": (
        "FLEX_NAME",
        "SHIPPED_DEFAULT_DIR",
        "BuiltHead",
        "ElasticModel",
        "HeadError",
        "HeadOptions",
        "SoftMaterial",
        "build_head",
        "cached_head",
        "compile_model",
        "default_head",
        "load_head",
        "with_elastic_model",
        "write_head",
    ),
    "check": (
        "MAX_REST_SAG_M",
        "MIN_LIP_OPENING_M",
        "CheckedHead",
        "HeadCheck",
        "build_checked_head",
        "check_head",
        "lip_gap_m",
    ),
    "refine": ("refine_mouth", "refined_head"),
    "reskin": ("reskin_folder", "reskin_head", "reskinned_head"),
    "shipped": ("SHIPPED_HEADS", "ShippedHead", "shipped_head"),
    "skinning": (
        "SkinningError",
        "TendonMaterial",
        "detect_skull_contacts",
        "footprint_ties",
        "injective_nearest",
        "proximity_order",
    ),
    "skull": ("JawActuator", "SkullPart", "SkullShape", "fit_skull", "head_dimensions"),
    "skullmesh": ("SkullError", "SkullFit", "SkullMeshes", "fit_skull_meshes"),
    "surface": (
        "CavityShape",
        "HeadShape",
        "HeadSurface",
        "SurfaceError",
        "cavity_depth_m",
        "load_surface",
        "procedural_head",
    ),
    "teeth": ("JawBone", "TeethError", "TeethSelection"),
    "innermouth": ("InnerMouthError", "InnerMouthSelection"),
    "tetra": ("MIN_VERTICES", "TetError", "TetMesh", "TetQuality", "tet_quality", "tetrahedralize"),
}
_SUBMODULE = {name: module for module, names in _EXPORTS.items() for name in names}
__all__ = sorted(_SUBMODULE)


def __getattr__(name: str) -> Any:
    try:
        module = _SUBMODULE[name]
    except KeyError:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
    value = getattr(importlib.import_module(f"{__name__}.{module}"), name)
    globals()[name] = value  # the next lookup is a plain attribute
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})
