"""Fidelity presets: the head and solver keys of a sweep, one registry entry per step of resolution.

A sweep's grid and timing say which bites; a preset says how finely the head is resolved, and with it
what the forces cost and how far they are from converged (``docs/convergence.md``, "Presets, and the
default"). Applying one (``--preset`` on the command lines, :func:`apply_preset` in Python) writes its
keys into the config, over the file's and under ``--set``: the stored config text lists them, so a
result never depends on what a preset meant when it was read.

The numbers below are the twelve-bite panel of ``sweeps/convergence.toml`` (quick timing, dt 1 ms, C
MuJoCo, float64), summed: soft-tissue impulse against ``converged``, and world-steps per second on one
thread of the 2-core CPU machine.
"""

from __future__ import annotations

import argparse
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any

from mjxbite.config import (
    ConfigError,
    HeadConfig,
    SweepConfig,
    default_config,
    load_config,
    parse_override,
    parse_stored_config,
    with_overrides,
)
from mjxbite.types import Fidelity, values

__all__ = [
    "PRESETS",
    "Preset",
    "add_preset_argument",
    "add_set_argument",
    "apply_preset",
    "apply_sets",
    "command_line_config",
    "fidelity_line",
    "fidelity_of",
]


@dataclass(frozen=True)
class Preset:
    """One fidelity: the config keys it sets and what it was measured to cost and to be off by."""

    fidelity: Fidelity
    summary: str  # one line: the head, its cost and its error, for --help and the docs
    overrides: Mapping[str, Any] = field(default_factory=dict)


#: What every preset sets, so that a preset replaces whatever head a config file names (a key left out
#: would keep the file's value, and with it a head no preset describes).
_PAPER_HEAD: dict[str, Any] = {
    "head.source": "default",
    "head.vertices": 342,
    "head.mouth_vertices": 0,
    "head.mouth_radius_mm": 75.0,
    "head.lip_max_edge_mm": 0.0,
    "head.refine_depth_mm": 0.0,
    "head.cavity_max_edge_mm": 0.0,
    "head.elastic_model": "built",
    "head.skinning": "built",
    "scene.timestep_s": 1e-3,
    "scene.iterations": 50,
}
# The shipped reference recipe (assets/heads/reference): graded, tied by footprint, lips at 7 mm; a head
# this fine needs CG's 200 iterations.
_REFERENCE_HEAD: dict[str, Any] = {
    **_PAPER_HEAD,
    "head.vertices": 1600,
    "head.mouth_vertices": 3000,
    "head.lip_max_edge_mm": 7.0,
    "head.elastic_model": "stvk",
    "head.skinning": "footprint",
    "scene.iterations": 200,
}

#: The presets, coarse to fine.
PRESETS: Mapping[Fidelity, Preset] = MappingProxyType(
    {
        preset.fidelity: preset
        for preset in (
            Preset(
                Fidelity.PAPER,
                "the paper's 342-vertex head (366 built), CG 50: ~300 world-steps/s a CPU thread; soft-tissue "
                "forces ~7x converged's, the bites ranked alike: for ranking, not for newtons",
                _PAPER_HEAD,
            ),
            Preset(
                Fidelity.FAST,
                "the shipped reference head (3,944 vertices; lips at 7 mm, cavity ~12 mm), StVK, CG 200: "
                "~12 world-steps/s; soft impulse 32% above converged's (Spearman 0.97)",
                _REFERENCE_HEAD,
            ),
            Preset(
                Fidelity.CONVERGED,
                "the reference with its cavity refined to 9 mm (8,353 vertices): ~3 world-steps/s; soft "
                "impulse within 3.9% of reference's (Spearman 0.99): the cheapest head that converges",
                {**_REFERENCE_HEAD, "head.refine_depth_mm": 90.0, "head.cavity_max_edge_mm": 9.0},
            ),
            Preset(
                Fidelity.REFERENCE,
                "the cavity refined to 7 mm too (12,878 vertices): ~1.5 world-steps/s; the check of converged",
                {**_REFERENCE_HEAD, "head.refine_depth_mm": 90.0},
            ),
        )
    }
)


def apply_preset(cfg: SweepConfig, name: str | None) -> SweepConfig:
    """``cfg`` with the head and solver keys of the preset ``name`` (``Fidelity``); None: ``cfg`` as is."""
    if name is None:
        return cfg
    if name not in values(Fidelity):
        raise ConfigError(
            f"unknown preset {name!r}: choose one of {', '.join(values(Fidelity))} (docs/convergence.md)",
            key="preset",
            source="<preset>",
        )
    return with_overrides(cfg, PRESETS[Fidelity(name)].overrides)


def add_preset_argument(parser: argparse.ArgumentParser) -> None:
    """``--preset NAME`` on a command line that reads a sweep config."""
    parser.add_argument(
        "--preset",
        choices=values(Fidelity),
        help="set the head and solver keys to a fidelity (applied over the config, under --set): "
        + "; ".join(f"{fidelity}: {preset.summary.split(':')[0]}" for fidelity, preset in PRESETS.items()),
    )


def add_set_argument(parser: argparse.ArgumentParser) -> None:
    """``--set KEY=VALUE`` (repeatable) on a command line that reads a sweep config."""
    parser.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a config key, e.g. --set scene.iterations=25 (repeatable; TOML values; wins over "
        "--preset)",
    )


def command_line_config(path: Path | str | None, preset: str | None, sets: Sequence[str] = ()) -> SweepConfig:
    """The config a command line means: the file (None: the default sweep), then the preset, then each
    ``--set KEY=VALUE``, so that a key given on the line wins over the preset's."""
    return apply_sets(apply_preset(load_config(path) if path is not None else default_config(), preset), sets)


def apply_sets(cfg: SweepConfig, sets: Sequence[str]) -> SweepConfig:
    """``cfg`` with each ``KEY=VALUE`` of ``sets`` (``--set`` texts, TOML values) applied; none: ``cfg``."""
    return with_overrides(cfg, dict(parse_override(text) for text in sets)) if sets else cfg


#: The head keys a preset leaves to the config: the tissue and the ties, not the mesh.
_MATERIAL_KEYS = (
    "young_pa",
    "poisson",
    "mass_kg",
    "mass_distribution",
    "material_convention",
    "tendon_stiffness",
    "tendon_damping",
    "tendon_max_stretch_m",
    "tendon_normalisation",
)


def _keys(fidelity: Fidelity, section: str) -> dict[str, Any]:
    return {k: v for k, v in PRESETS[fidelity].overrides.items() if k.startswith(section + ".")}


def fidelity_of(cfg: SweepConfig) -> Fidelity | None:
    """The preset whose head ``cfg`` has (every ``head.`` key equal; None: a head no preset describes)."""
    return next((f for f in Fidelity if with_overrides(cfg, _keys(f, "head")) == cfg), None)


def fidelity_line(config_text: str | None) -> str:
    """One line for a report: which preset's head a results file's stored config has, what that head is
    off by, and where its solver keys differ from the preset's."""
    if not config_text:
        return "unknown: the file stores no config"
    try:
        cfg = parse_stored_config(config_text)
    except ConfigError as exc:
        return f"unknown: the stored config does not load ({exc.problem})"
    fidelity = fidelity_of(cfg)
    if fidelity is None:
        return (
            "no preset's head: its soft-tissue forces are not measured against a converged head; compare "
            "bites on it by rank (docs/convergence.md)"
        )
    differ = [
        f"{key} {getattr(cfg.scene, key.split('.')[1])} (the preset's {value})"
        for key, value in _keys(fidelity, "scene").items()
        if getattr(cfg.scene, key.split(".")[1]) != value
    ]
    # the presets' numbers were measured at the paper's material and the default tendons
    material = [
        f"head.{name} {getattr(cfg.head, name)}"
        for name in _MATERIAL_KEYS
        if getattr(cfg.head, name) != getattr(HeadConfig(), name)
    ]
    line = f"{fidelity} preset: {PRESETS[fidelity].summary}"
    if differ:
        line += f"; run at {', '.join(differ)}"
    if material:
        line += f"; its numbers were measured at the default material, not at {', '.join(material)}"
    return line
