"""The paper's two studies, end to end: entry (alpha x d), then exit (beta x e) at the best entry.

    python -m mjxbite.paper [--engine auto|cpu|warp] [--out-dir results/paper] [--exit-at best|soft|paper]
                            [--preset NAME] [--set KEY=VALUE ...]

Runs ``sweeps/paper_entry.toml``, picks the entry with the lowest f_t total among stable trajectories
(the paper's procedure; ``--exit-at soft`` picks the lowest soft-tissue impulse instead, ``--exit-at
paper`` the paper's 90 deg / 70 mm), runs ``sweeps/paper_exit.toml`` there, and prints a table per
metric: the paper's f_t total and peak (Figs. 5 and 6; they depend on the engine and the mesh), and the
soft-tissue impulse, sustained peak and bone impulse, which do not depend on the collider's contact
count (docs/metrics.md), with the tied-best bites of each study and the paper's findings. ``--preset`` and
``--set`` apply to both studies, as on ``python -m mjxbite.sweep`` (the exit study's entry is set after
them). Both sweeps stream to HDF5 and can be resumed.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

import pandas as pd

from mjxbite.config import SweepConfig, with_overrides
from mjxbite.errors import handle_errors, one_line
from mjxbite.presets import add_preset_argument, add_set_argument, command_line_config
from mjxbite.ranking import best_row, describe
from mjxbite.sweep import SweepSummary, run_sweep

__all__ = ["EXIT_AT", "PAPER_FINDINGS", "TABLE_METRICS", "main", "run_paper", "study_tables"]

SWEEPS = Path(__file__).resolve().parents[1] / "sweeps"

#: What the paper reports (Sec. III-B), for the side-by-side in the printed summary.
PAPER_FINDINGS = {
    "optimum": "alpha 90 deg, d 70 mm, beta 90 deg, e 10 mm",
    "lowest entry total": "993.99 N at alpha 90, d 70",
    "lowest entry peak": "2.08 N at alpha 110, d 50 (2.89 N at 90/70)",
    "exit trend": "peak rises with exit depth e; beta near 90 lowest",
}

#: One table per metric, the paper's f_t first (docs/metrics.md says what each depends on).
TABLE_METRICS = (
    "total_force_n",
    "peak_force_n",
    "soft_impulse_n_s",
    "soft_sustained_peak_force_n",
    "bone_impulse_n_s",
)

#: ``--exit-at`` -> the entry metric whose lowest value picks the exit study's entry (None: the paper's).
EXIT_AT: dict[str, str | None] = {"best": "total_force_n", "soft": "soft_impulse_n_s", "paper": None}
PAPER_ENTRY = (90.0, 70.0)


def study_tables(frame: pd.DataFrame, rows: str, cols: str) -> dict[str, pd.DataFrame]:
    """A ``rows`` x ``cols`` table of each of ``TABLE_METRICS`` the frame has (stable trajectories only,
    NaN elsewhere; where several bites share a cell, their lowest value)."""
    ok = frame[frame["status"] == "ok"]
    return {
        metric: ok.pivot_table(index=rows, columns=cols, values=metric, aggfunc="min")
        for metric in TABLE_METRICS
        if metric in frame.columns
    }


def _markdown(title: str, tables: dict[str, pd.DataFrame], summary: SweepSummary) -> str:
    parts = [f"## {title}", "", f"head: {summary.head}", ""]
    parts += [f"- best by {describe(tie)}" for tie in summary.ties.values()]
    parts += [f"- {note}" for note in summary.tie_notes]
    for metric, table in tables.items():
        parts.append(f"\n{metric} (rows {table.index.name}, columns {table.columns.name})\n\n```")
        parts.append(table.round(2).to_string())
        parts.append("```")
    return "\n".join(parts) + "\n"


def _exit_entry(entry_frame: pd.DataFrame, exit_at: str) -> tuple[float, float]:
    metric = EXIT_AT[exit_at]
    best = best_row(entry_frame, metric) if metric is not None else None
    return (best["entry_angle_deg"], best["insertion_depth_mm"]) if best is not None else PAPER_ENTRY


def run_paper(
    out_dir: Path,
    *,
    engine: str | None = None,
    exit_at: str = "best",
    resume: bool = False,
    preset: str | None = None,
    sets: Sequence[str] = (),
) -> str:
    """Run both studies into ``out_dir`` and return the Markdown tables (also written to tables.md).

    ``preset`` and ``sets`` (``KEY=VALUE``) apply to both studies' configs; both are checked before the
    entry study starts, so a typo costs nothing."""
    from mjxbite.store import load

    if exit_at not in EXIT_AT:
        raise ValueError(f"exit_at {exit_at!r}: choose one of {', '.join(EXIT_AT)}")
    entry_cfg = command_line_config(SWEEPS / "paper_entry.toml", preset, sets)
    exit_base: SweepConfig = command_line_config(SWEEPS / "paper_exit.toml", preset, sets)
    out_dir.mkdir(parents=True, exist_ok=True)
    entry = run_sweep(
        entry_cfg,
        out_dir / "paper_entry.h5",
        engine=engine,
        resume=resume,
        report_dir=out_dir / "entry_report",
    )
    entry_frame = load(entry.out)
    alpha, depth = _exit_entry(entry_frame, exit_at)
    exit_cfg = with_overrides(
        exit_base, {"grid.entry_angle_deg": [alpha], "grid.insertion_depth_mm": [depth]}
    )
    exit_ = run_sweep(
        exit_cfg, out_dir / "paper_exit.h5", engine=engine, resume=resume, report_dir=out_dir / "exit_report"
    )
    exit_frame = load(exit_.out)
    text = "\n".join(
        [
            "# The paper's two studies, reproduced",
            "",
            "f_t's total and peak are the paper's metrics: a mean per contact point, they change with the "
            "engine's collider and the mesh. The soft-tissue impulse and sustained peak do not depend on how "
            "many points a collider makes, and converge with the mesh (docs/metrics.md); the head: lines say "
            "what this head's forces are off by.",
            "",
            _markdown(
                "Entry study (paper Fig. 5)",
                study_tables(entry_frame, "entry_angle_deg", "insertion_depth_mm"),
                entry,
            ),
            _markdown(
                f"Exit study at alpha {alpha:g} deg, d {depth:g} mm (paper Fig. 6)",
                study_tables(exit_frame, "exit_angle_deg", "exit_depth_mm"),
                exit_,
            ),
            "## The paper reports",
            *[f"- {k}: {v}" for k, v in PAPER_FINDINGS.items()],
            "",
        ]
    )
    (out_dir / "tables.md").write_text(text)
    return text


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m mjxbite.paper",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--engine", default=None, help="auto | cpu | mjx | warp (default: the configs')")
    p.add_argument("--out-dir", type=Path, default=Path("results/paper"))
    p.add_argument(
        "--exit-at",
        choices=list(EXIT_AT),
        default="best",
        help="the exit study's entry: best (lowest f_t total, the paper's procedure), soft (lowest "
        "soft-tissue impulse) or paper (90 deg, 70 mm)",
    )
    p.add_argument("--resume", action="store_true")
    add_preset_argument(p)
    add_set_argument(p)
    return p


@handle_errors  # a user error (mjxbite.errors.Error) is one line "error: ..." and exit 2; a bug, a traceback
def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        text = run_paper(
            args.out_dir,
            engine=args.engine,
            exit_at=args.exit_at,
            resume=args.resume,
            preset=args.preset,
            sets=args.set,
        )
        print(text)
    except OSError as exc:  # e.g. --out-dir not writable
        print(f"error: {one_line(exc)}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
