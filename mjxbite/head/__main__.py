"""``python -m mjxbite.head``: build a soft head folder, or check one's stability.

    python -m mjxbite.head build --out DIR [--mesh PATH --units m --up y --forward z --mouth X,Y,Z]
                                 [--teeth [auto|1,2,...]] [--inner-mouth [auto|K]]
                                 [--vertices 342] [--young PA --poisson NU] [--rest-jaw-deg 15]
                                 [--mass-distribution even|volume] [--envelope-mm MM]
                                 [--mouth-vertices N --mouth-radius-mm 75] [--max-tie-compression 0.5]
                                 [--elastic-model stable_neo_hookean|stvk] [--skinning contacts|footprint]
                                 [--skull PATH --jaw PATH --skull-units m --skull-up y --skull-forward x]
                                 [--skull-scale S] [--tmj X,Y,Z] [--jaw-mesh-deg 0]
                                 [--skull-transform M11,M12,...,M44] [--attempts 3 | --no-check]
                                 [--tetwild-time-limit-s 120]
    python -m mjxbite.head check DIR
    python -m mjxbite.head refine DIR --out DIR2 --max-edge-mm 7 [--radius-mm 30] [--depth-mm 0]
    python -m mjxbite.head reskin DIR --out DIR2 --skinning footprint|contacts
    python -m mjxbite.head inspect --mesh PATH [--preview PNG] [--units m --up y --forward z --mouth X,Y,Z]

Without ``--skull`` the procedural skull is fitted. ``--skull`` / ``--jaw`` give an upper skull and a
mandible mesh (one frame, e.g. OpenSim's hat_skull.stl / hat_jaw.stl: metres, Y up, X forward); they are
cut into convex pieces and fitted inside the head: incisors just behind the lips, a uniform scale that
leaves 4 mm of tissue over the cranial vault, the jaw hinge through the condyles. ``--skull-scale``
fixes the scale, ``--tmj`` the hinge centre (skull files' coordinates and units), ``--jaw-mesh-deg`` the
opening the jaw mesh is drawn at, ``--skull-transform`` (16 numbers, row-major) the whole placement from
the files' coordinates to the mouth frame in metres.

``--teeth`` keeps a scan's teeth (separate parts of the mesh) as rigid bone the spoon can hit: alone,
the parts that lie behind the lips (``mjxbite.head.teeth``); or the parts by number, as ``inspect``
lists them. Each goes to the upper skull or the mandible by the mouth plane. ``--inner-mouth`` carves the
oral cavity along the scan's own inner mouth (a lining part behind the lips, or the skin's own inner
surface) instead of the procedural cavity (``mjxbite.head.innermouth``).

``--mass-distribution volume`` shares the mass by element volume instead of evenly (the paper): a
scanned head's thin parts (lips, ears, a neck flap) then no longer sag under an even share of 5 kg.
``--envelope-mm 2`` lets fTetWild move a detailed scan's surface by up to 2 mm, which meshes it tens of
times faster and with better elements than its default (~0.4 mm). ``--max-tie-compression 0.5`` frees
the skull and mandible ties that closing the jaw would crush together (a scan modelled with the mouth
open: its mouth corners), at some cost to the lips' opening (docs/head-model.md, "Known gaps").
``--elastic-model`` picks the tissue's element energy: MuJoCo 4's Stable Neo-Hookean (the default) pushes
an element that closing the jaw crushed inside out back; ``stvk`` is MuJoCo's default, with which such an
element can stay inverted (heads built before 2026-12-16, the shipped one among them).
``--tetwild-time-limit-s`` bounds one fTetWild run: fTetWild stalls for many minutes on a few inputs, not
reproducibly, and a run past the limit is stopped and counted as a failed trial.

``build`` checks the head it built as ``check`` does and rebuilds while the check fails, at most
``--attempts`` builds (fTetWild's mesh differs per build); the last build is written either way, and
the exit status is the check's.

``--skinning`` picks how the tissue is tied to the bones: ``contacts`` (the paper's eq. 1: each
skull-flex contact's nearest unused vertex, every tie of a bone an equal share of its stiffness) or
``footprint`` (the bone surface inside the tissue, each patch held by the corners of its element, each
tie's share its area: the same stiffness per bone area on every build; docs/convergence.md).
``reskin`` ties a built head again by the other rule, same mesh (``mjxbite.head.reskin``).

``refine`` bisects a built head's elements near the lips (and along the cavity with ``--depth-mm``)
until none there has an edge over ``--max-edge-mm``, keeping its surface, skinning and labels
(``mjxbite.head.refine``): the lips' force falls with their element size (docs/convergence.md).

Only parses arguments and calls library functions; user errors print one ``error: ...`` line and exit 2.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

from mjxbite.cliargs import finite_float, nonnegative_int, positive_int
from mjxbite.errors import handle_errors
from mjxbite.head.build import (
    BuiltHead,
    ElasticModel,
    HeadError,
    HeadOptions,
    SoftMaterial,
    build_head,
    load_head,
    write_head,
)
from mjxbite.head.innermouth import InnerMouthSelection
from mjxbite.head.mass import MASS_DISTRIBUTIONS
from mjxbite.head.skullmesh import SkullMeshes
from mjxbite.head.surface import HeadShape, load_surface, procedural_head
from mjxbite.head.teeth import TeethSelection
from mjxbite.head.tetra import MouthRefinement
from mjxbite.head.tetwild import TETWILD_TIME_LIMIT_S
from mjxbite.types import SkinningRule

if TYPE_CHECKING:
    from mjxbite.head.check import HeadCheck


def _numbers(text: str, count: int, what: str) -> tuple[float, ...]:
    try:
        values = tuple(finite_float(x) for x in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
    if len(values) != count:
        raise argparse.ArgumentTypeError(f"expected {what}, got {len(values)} numbers in {text!r}")
    return values


def _teeth(text: str) -> TeethSelection:
    if text == "auto":
        return TeethSelection()
    try:
        return TeethSelection(parts=tuple(positive_int(x) for x in text.split(",")))
    except argparse.ArgumentTypeError:
        raise argparse.ArgumentTypeError(
            f"expected auto or part numbers 1,2,... (as inspect lists them), got {text!r}"
        ) from None


def _inner_mouth(text: str) -> InnerMouthSelection:
    if text == "auto":
        return InnerMouthSelection()
    try:
        return InnerMouthSelection(part=nonnegative_int(text))
    except argparse.ArgumentTypeError:
        raise argparse.ArgumentTypeError(
            f"expected auto or a part number (0: the skin's own inner surface), got {text!r}"
        ) from None


def _triple(text: str) -> tuple[float, float, float]:
    return _numbers(text, 3, "X,Y,Z (three numbers)")  # type: ignore[return-value]


def _matrix(text: str) -> tuple[float, ...]:
    return _numbers(text, 16, "16 comma-separated numbers (a row-major 4x4)")


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m mjxbite.head", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)

    b = sub.add_parser("build", help="build a head folder (head.xml, head.json, surface.stl)")
    b.add_argument("--out", required=True, help="output folder")
    b.add_argument("--mesh", help="head surface mesh (OBJ/STL/PLY); default: the procedural head")
    b.add_argument("--units", default="m", choices=["m", "dm", "cm", "mm"], help="units of --mesh")
    b.add_argument("--up", default="y", help="the mesh's up axis (x, y, z, optionally signed)")
    b.add_argument("--forward", default="z", help="the axis the face looks along (x|y|z|-x|-y|-z)")
    b.add_argument("--mouth", type=_triple, help="lip centre X,Y,Z in the mesh's own coordinates and units")
    b.add_argument(
        "--teeth",
        nargs="?",
        const=TeethSelection(),
        type=_teeth,
        help="keep the mesh's teeth parts as bone (alone: the parts behind the lips; or part numbers "
        "1,2 as inspect lists them); upper or lower set by the mouth plane",
    )
    b.add_argument(
        "--inner-mouth",
        nargs="?",
        const=InnerMouthSelection(),
        type=_inner_mouth,
        help="the mesh's own inner mouth as the oral cavity instead of the procedural one (alone: an open "
        "part behind the lips, else the skin's own inner surface; or a part number, 0 the skin)",
    )
    b.add_argument("--vertices", type=int, default=HeadOptions().vertices, help="target tet vertex count")
    b.add_argument("--young", type=finite_float, default=SoftMaterial().young_pa, help="Young's modulus (Pa)")
    b.add_argument(
        "--poisson", type=finite_float, default=SoftMaterial().poisson, help="Poisson ratio (0, 0.5)"
    )
    b.add_argument(
        "--mass-distribution",
        default=SoftMaterial().mass_distribution,
        choices=list(MASS_DISTRIBUTIONS),
        help="share the mass evenly over the vertices (the paper) or by element volume (scanned heads)",
    )
    b.add_argument(
        "--envelope-mm",
        type=finite_float,
        help="how far the tet surface may stray from the mesh (default: fTetWild's, ~0.4 mm); ~2 for scans",
    )
    b.add_argument(
        "--tetwild-time-limit-s",
        type=finite_float,
        default=TETWILD_TIME_LIMIT_S,
        metavar="S",
        help="how long one fTetWild run may take before it is stopped and the next trial meshes a slightly "
        "different decimation (fTetWild stalls on a few inputs); raise it for a large mesh on a slow machine",
    )
    b.add_argument(
        "--max-tie-compression",
        type=finite_float,
        help="release skull and mandible ties that closing the jaw would drive closer than (1 - this) of "
        "their distance, e.g. 0.5 for a scan modelled with the mouth open: fewer elements crushed, but it can "
        "free the lower lip (default: keep every tie)",
    )
    b.add_argument(
        "--elastic-model",
        default=HeadOptions().elastic_model,
        choices=list(ElasticModel),
        help="the tissue's element energy: stable_neo_hookean (pushes an element crushed inside out back) "
        "or stvk (MuJoCo's default, as heads were built before 2026-12-16)",
    )
    b.add_argument(
        "--skinning",
        default=HeadOptions().skinning,
        choices=list(SkinningRule),
        help="how the tissue is tied to the bones: contacts (the paper's eq. 1) or footprint (the bone "
        "area in the tissue, the same on every build; docs/convergence.md)",
    )
    b.add_argument(
        "--mouth-vertices",
        type=positive_int,
        help="grade the mesh: decimate the surface around the mouth as finely as a uniform N-vertex "
        "surface (e.g. 1500), the rest as coarse as --vertices needs (docs/convergence.md)",
    )
    b.add_argument(
        "--mouth-radius-mm",
        type=finite_float,
        default=MouthRefinement.radius_m * 1000.0,
        help="radius of the fine region around the mouth (centre 50 mm behind the lips), mm",
    )
    b.add_argument(
        "--rest-jaw-deg",
        type=finite_float,
        default=HeadShape().rest_jaw_deg,
        help="jaw opening the mesh shows",
    )
    b.add_argument("--skull", help="upper skull mesh (OBJ/STL/PLY); default: the procedural skull")
    b.add_argument("--jaw", help="mandible mesh, in the same frame as --skull (required with --skull)")
    b.add_argument(
        "--skull-units", default="m", choices=["m", "dm", "cm", "mm"], help="units of the skull meshes"
    )
    b.add_argument("--skull-up", default="y", help="the skull meshes' up axis (OpenSim: y)")
    b.add_argument("--skull-forward", default="x", help="the axis the skull's face looks along (OpenSim: x)")
    b.add_argument(
        "--skull-scale", type=finite_float, help="uniform skull scale (default: fitted to the head)"
    )
    b.add_argument("--tmj", type=_triple, help="jaw hinge centre X,Y,Z in the skull files' coordinates")
    b.add_argument(
        "--jaw-mesh-deg", type=finite_float, default=0.0, help="jaw opening the --jaw mesh is drawn at"
    )
    b.add_argument("--skull-transform", type=_matrix, help="row-major 4x4: skull files -> mouth frame (m)")
    b.add_argument(
        "--attempts",
        type=positive_int,
        default=3,
        help="check the head (as 'check' does) and rebuild while it fails, at most this many builds: "
        "fTetWild's mesh differs per build and a few in a hundred fail (default 3)",
    )
    b.add_argument("--no-check", action="store_true", help="build once and write it unchecked")

    c = sub.add_parser("check", help="simulate a head folder at rest and through a jaw cycle")
    c.add_argument("dir", help="head folder")

    r = sub.add_parser("refine", help="refine a head folder's elements at the lips (and cavity), same shape")
    r.add_argument("dir", help="head folder to refine")
    r.add_argument("--out", required=True, help="output folder (a new one: the source stays as it is)")
    r.add_argument(
        "--max-edge-mm",
        type=finite_float,
        required=True,
        help="longest edge left there (7: docs/convergence.md)",
    )
    r.add_argument("--radius-mm", type=finite_float, default=30.0, help="around the lip centre (default 30)")
    r.add_argument(
        "--depth-mm",
        type=finite_float,
        default=0.0,
        help="also along the mouth's axis this far behind the lips, where the bowl presses (default 0)",
    )

    s = sub.add_parser(
        "reskin", help="tie a head folder's tissue to its bones again by another rule, same mesh"
    )
    s.add_argument("dir", help="head folder to skin again")
    s.add_argument("--out", required=True, help="output folder (a new one: the source stays as it is)")
    s.add_argument("--skinning", required=True, choices=list(SkinningRule), help="the rule to tie by")

    i = sub.add_parser(
        "inspect", help="what a mesh looks like before a build: units, parts, holes, up, forward, mouth"
    )
    i.add_argument("--mesh", required=True, help="head surface mesh (OBJ/STL/PLY)")
    i.add_argument("--units", choices=["m", "dm", "cm", "mm"], help="units of --mesh (default: guessed)")
    i.add_argument("--up", help="the mesh's up axis (default: guessed)")
    i.add_argument("--forward", help="the axis the face looks along (default: guessed)")
    i.add_argument(
        "--mouth", type=_triple, help="lip centre X,Y,Z in the mesh's coordinates (default: guessed)"
    )
    i.add_argument("--preview", help="labelled preview image (PNG; default: <mesh stem>_preview.png here)")
    return parser


def _inspect(args: argparse.Namespace) -> int:
    from mjxbite.head.inspect import inspect_mesh, write_preview

    found = inspect_mesh(args.mesh, units=args.units, up=args.up, forward=args.forward, mouth=args.mouth)
    print(found.report())
    preview = write_preview(found, args.preview or f"{Path(args.mesh).stem}_preview.png")
    print(f"preview: {preview}")
    return 0


def _say(msg: str) -> None:
    print(msg, flush=True)


def _build(args: argparse.Namespace) -> int:
    t0 = time.perf_counter()
    if not 0.0 < args.poisson < 0.5:
        raise HeadError(f"--poisson {args.poisson:g} is out of range (0, 0.5)")
    if args.young <= 0:
        raise HeadError(f"--young {args.young:g} must be positive (Pa)")
    if args.envelope_mm is not None and not args.envelope_mm > 0:
        raise HeadError(f"--envelope-mm {args.envelope_mm:g} must be positive")
    if args.max_tie_compression is not None and not 0.0 < args.max_tie_compression < 1.0:
        raise HeadError(f"--max-tie-compression {args.max_tie_compression:g} must lie in (0, 1), e.g. 0.5")
    if args.mesh:
        _say(f"loading {args.mesh}")
        surface = load_surface(
            args.mesh,
            units=args.units,
            up=args.up,
            forward=args.forward,
            mouth=args.mouth,
            rest_jaw_deg=args.rest_jaw_deg,
            teeth=args.teeth,
            inner_mouth=args.inner_mouth,
        )
        for line in surface.repairs.lines():
            _say(f"  repaired: {line}")
        for tooth in surface.teeth:
            _say(f"  teeth: part {tooth.part} ({len(tooth.mesh.faces):,} faces) on the {tooth.bone}")
        if surface.inner_mouth is not None:
            lining = surface.inner_mouth
            which = f"part {lining.part} ({lining.faces:,} faces)" if lining.part else "the skin's own"
            _say(f"  oral cavity: {which}, {1000 * lining.depth_m:.0f} mm deep")
        if surface.holes:
            _say("  capped: " + ", ".join(f"{h['kind']} ({h['edges']} edges)" for h in surface.holes))
    else:
        for flag in ("teeth", "inner_mouth"):
            if getattr(args, flag) is not None:
                raise HeadError(f"--{flag.replace('_', '-')} takes its surface from a scan: it needs --mesh")
        _say("generating the procedural head surface")
        surface = procedural_head(replace(HeadShape(), rest_jaw_deg=args.rest_jaw_deg))
    material = replace(
        SoftMaterial(), young_pa=args.young, poisson=args.poisson, mass_distribution=args.mass_distribution
    )
    options = HeadOptions(
        vertices=args.vertices,
        material=material,
        skull_meshes=_skull_meshes(args),
        envelope_m=None if args.envelope_mm is None else args.envelope_mm / 1000.0,
        max_tie_compression=args.max_tie_compression,
        elastic_model=args.elastic_model,
        skinning=args.skinning,
        tetwild_time_limit_s=args.tetwild_time_limit_s,
        mouth=None
        if args.mouth_vertices is None
        else MouthRefinement(surface_vertices=args.mouth_vertices, radius_m=args.mouth_radius_mm / 1000.0),
    )

    def write(head: BuiltHead) -> None:
        out = write_head(head, args.out)
        _say(f"wrote {out}/head.xml, head.json, surface.stl in {time.perf_counter() - t0:.1f} s")

    if args.no_check:
        write(build_head(surface, options, progress=_say))
        return 0
    from mjxbite.head.check import build_checked_head

    checked = build_checked_head(surface, options, attempts=args.attempts, progress=_say)
    write(checked.head)  # also a head that failed every attempt: the report says why, nothing is lost
    verdict = "passed" if checked.check.ok else "failed, written anyway"
    _say(f"check of build {checked.builds} of at most {args.attempts} ({verdict}):")
    return _report(checked.head, checked.check)


def _skull_meshes(args: argparse.Namespace) -> SkullMeshes | None:
    """The user skull from ``--skull`` / ``--jaw`` and their overrides, or None for the procedural one."""
    if not args.skull and not args.jaw:
        for flag in ("skull_scale", "tmj", "skull_transform"):
            if getattr(args, flag) is not None:
                raise HeadError(f"--{flag.replace('_', '-')} needs --skull and --jaw")
        return None
    if not (args.skull and args.jaw):
        raise HeadError("--skull and --jaw go together: pass both the upper skull and the mandible mesh")
    return SkullMeshes(
        skull_path=args.skull,
        jaw_path=args.jaw,
        units=args.skull_units,
        up=args.skull_up,
        forward=args.skull_forward,
        jaw_mesh_deg=args.jaw_mesh_deg,
        scale=args.skull_scale,
        tmj=args.tmj,
        transform=args.skull_transform,
    )


def _check(args: argparse.Namespace) -> int:
    from mjxbite.head.check import check_head

    head = load_head(args.dir)
    _say(f"checking {args.dir}: {head.info.get('nvertex')} vertices, {head.info.get('ntendon')} tendons")
    last = [-1]

    def progress(frac: float) -> None:
        pct = int(100 * frac)
        if pct != last[0]:
            last[0] = pct
            _say(f"  simulated {pct:3d}%")

    return _report(head, check_head(head, progress=progress))


def _refine(args: argparse.Namespace) -> int:
    from mjxbite.head.refine import refine_mouth

    source, out = Path(args.dir), Path(args.out)
    if out.resolve() == source.resolve():
        raise HeadError(f"--out {out} is the head being refined: write the refined head to a new folder")
    head = load_head(source)
    refined = refine_mouth(
        head,
        max_edge_m=args.max_edge_mm / 1000.0,
        radius_m=args.radius_mm / 1000.0,
        depth_m=args.depth_mm / 1000.0,
    )
    write_head(refined, out)
    if (source / "surface.stl").is_file():  # the surface is unchanged: new vertices sit on its facets
        shutil.copyfile(source / "surface.stl", out / "surface.stl")
    _say(
        f"refined {source}: {head.info['nvertex']} -> {refined.info['nvertex']} vertices, "
        f"{refined.info['ntet']} tets; wrote {out}"
    )
    _say(
        "a finer head may need more solver iterations: if a sweep's first step warns, set "
        "scene.iterations = 200 (docs/convergence.md)"
    )
    return 0


def _reskin(args: argparse.Namespace) -> int:
    from mjxbite.head.reskin import reskin_folder

    source, out = Path(args.dir), Path(args.out)
    if out.resolve() == source.resolve():
        raise HeadError(f"--out {out} is the head being skinned again: write it to a new folder")
    head = reskin_folder(source, args.skinning)
    write_head(head, out)
    if (source / "surface.stl").is_file():  # the same surface: the mesh is unchanged
        shutil.copyfile(source / "surface.stl", out / "surface.stl")
    _say(
        f"skinned {source} again by {args.skinning} (built by {head.info['reskinned_from']}): "
        f"{head.info['ntendon']} tendons, {head.info['ntendon_mandible']} on the mandible; wrote {out}"
    )
    _say(f"check it before a sweep: python -m mjxbite.head check {out}")
    return 0


def _report(head: BuiltHead, result: HeadCheck) -> int:
    """Print the check's table, its verdict and hints on what to change; 0 if it passed, else 1."""
    from mjxbite.head.check import MAX_REST_SAG_M, MIN_LIP_OPENING_M

    opening = result.lip_gap_open_m - result.lip_gap_closed_m
    rows = [
        ("finite (no NaN)", "yes" if result.finite else "NO", "yes"),
        ("MuJoCo warnings", ", ".join(f"{k}={v}" for k, v in result.warnings.items()) or "none", "none"),
        ("rest sag (mm)", f"{1000 * result.rest_sag_m:.2f}", f"< {1000 * MAX_REST_SAG_M:.1f}"),
        ("  at (mm, mouth frame)", ", ".join(f"{1000 * x:.0f}" for x in result.rest_sag_at_m), ""),
        ("lip gap rest (mm)", f"{1000 * result.lip_gap_rest_m:.1f}", ""),
        ("lip gap closed (mm)", f"{1000 * result.lip_gap_closed_m:.1f}", ""),
        ("lip gap open (mm)", f"{1000 * result.lip_gap_open_m:.1f}", ""),
        ("lip opening (mm)", f"{1000 * opening:.2f}", f"> {1000 * MIN_LIP_OPENING_M:.1f}"),
        ("return after cycle (mm)", f"{1000 * result.returned_m:.2f}", ""),
        ("elements inverted by the cycle", f"{result.inverted_elements}", "0"),
        ("  largest of them (mm^3)", f"{1e9 * result.largest_inverted_m3:.0f}", ""),
        (
            "elements crushed during the cycle",
            f"{result.crushed_in_cycle}",
            "(most right themselves; a report)",
        ),
        ("elements inverted at rest", f"{result.inverted_at_rest}", "(slivers; a report)"),
        ("speed (steps/s)", f"{result.steps_per_s:.0f}", ""),
    ]
    width = max(len(r[0]) for r in rows)
    vwidth = max(len(r[1]) for r in rows)
    for name, value, bound in rows:
        print(f"{name:<{width}}  {value:>{vwidth}}  {bound}")
    print("OK" if result.ok else "FAIL")
    if result.inverted_elements:
        print(
            "hint: closing the jaw crushed elements inside out and they stayed so; fTetWild's mesh differs "
            "per build, so rebuild, or build more --vertices"
        )
    even = head.info.get("material", {}).get("mass_distribution", "even") == "even"
    if result.rest_sag_m >= MAX_REST_SAG_M and even:
        print(
            "hint: the mass is shared evenly over the vertices, so thin parts far from bone (lips, ears, "
            "a neck flap) carry as much as the rest; rebuild with --mass-distribution volume"
        )
    return 0 if result.ok else 1


@handle_errors  # a user error (mjxbite.errors.Error) is one line "error: ..." and exit 2; a bug, a traceback
def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    return {
        "build": _build,
        "check": _check,
        "inspect": _inspect,
        "refine": _refine,
        "reskin": _reskin,
    }[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
