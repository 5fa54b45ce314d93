"""How often a fresh build fails the jaw cycle of ``check_head`` (docs/head-model.md, "Known gaps").

fTetWild's mesh differs per build, so this builds the ICT scan (as tests/test_head_build.py does), the
messy procedural scan of tests/test_head_holes.py or the procedural head (default options) ``--builds``
times, checks each, and prints one line a build: vertices, ties released, elements crushed during the
cycle (inside out at some step, upright at rest), those left inside out at the end and the largest of
them, sag, lip opening, return, speed. ``--max-tie-compression none``, ``--no-turn-mandible`` and
``--elastic-model stvk`` give the builds of before 2026-12-16; ``--paired`` checks each build with both
elastic models (the same mesh and skinning: the model is only applied when the head is compiled). Run
from the repository root: ``python benchmarks/jaw_cycle.py --head ict --builds 20`` (10-40 s a build
here, twice that paired; the messy scan 1-2 min).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

from test_head_build import ICT_MESH, ICT_MOUTH, ICT_OPTIONS  # noqa: E402
from test_head_holes import SCAN_OPTIONS, _messy  # noqa: E402

from mjxbite.head import (  # noqa: E402
    ElasticModel,
    HeadOptions,
    build_head,
    check_head,
    load_surface,
    procedural_head,
    with_elastic_model,
)


def _surface(head: str, work: Path):
    if head == "ict":
        return load_surface(
            ICT_MESH, units="m", up="y", forward="z", mouth=ICT_MOUTH, rest_jaw_deg=25.0
        ), ICT_OPTIONS
    if head == "procedural":
        return procedural_head(), HeadOptions()
    mesh, _, _ = _messy(procedural_head().mesh)
    mesh.export(work / "messy_scan.ply")
    surface = load_surface(work / "messy_scan.ply", units="m", up="z", forward="x", rest_jaw_deg=15.0)
    return surface, SCAN_OPTIONS


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--head", choices=["ict", "messy", "procedural"], default="ict")
    parser.add_argument("--builds", type=int, default=10)
    parser.add_argument(
        "--max-tie-compression", default="options", help="a number, none, or options (the test's)"
    )
    parser.add_argument("--no-turn-mandible", action="store_true")
    parser.add_argument(
        "--elastic-model", choices=list(ElasticModel), default=ElasticModel.STABLE_NEO_HOOKEAN
    )
    parser.add_argument("--paired", action="store_true", help="check every build with both elastic models")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as work:
        surface, options = _surface(args.head, Path(work))
    if args.max_tie_compression != "options":
        ratio = None if args.max_tie_compression == "none" else float(args.max_tie_compression)
        options = replace(options, max_tie_compression=ratio)
    options = replace(
        options, turn_mandible_to_rest=not args.no_turn_mandible, elastic_model=args.elastic_model
    )
    models = list(ElasticModel) if args.paired else [options.elastic_model]
    failed = dict.fromkeys(models, 0)
    for build in range(1, args.builds + 1):
        head = build_head(surface, options)
        for model in models:
            c = check_head(with_elastic_model(head, model))
            failed[model] += not c.ok
            print(
                f"build {build} {model}: {head.info['nvertex']} vertices, "
                f"{head.info.get('ties_released', 0)} ties released, "
                f"{c.crushed_in_cycle} crushed in the cycle, {c.inverted_elements} left inverted "
                f"(largest {1e9 * c.largest_inverted_m3:.0f} mm^3), sag {1000 * c.rest_sag_m:.1f} mm, "
                f"lip opening {1000 * (c.lip_gap_open_m - c.lip_gap_closed_m):.1f} mm, "
                f"returned {1000 * c.returned_m:.2f} mm, {c.steps_per_s:.0f} steps/s: "
                f"{'OK' if c.ok else 'FAIL ' + ', '.join(c.failures())}",
                flush=True,
            )
    for model in models:
        print(f"{model}: {failed[model]} of {args.builds} builds failed the check")


if __name__ == "__main__":
    main()
