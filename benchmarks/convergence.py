"""Mesh and timestep convergence of the force metrics (docs/convergence.md).

``run`` sweeps the twelve-bite panel of ``sweeps/convergence.toml`` for each head folder (and timestep)
given, one sweep after another, and appends every trajectory's metrics to one CSV (columns ``head``,
``nvertex``, ``timestep_s``, ``engine``, ``wall_s``), so a run cut short keeps what finished:

    python benchmarks/convergence.py run --engine warp --out $OUT/conv.csv HEAD_DIR [HEAD_DIR ...]
    python benchmarks/convergence.py run --engine warp --timesteps 2e-3,1e-3,2.5e-4 --out ... HEAD_DIR

``tables`` turns one or more such CSVs into the markdown tables of docs/convergence.md: per run the panel
sum of each metric, its change against the reference run (``--reference``, default the finest head),
the Spearman rank correlation of the panel against it, and a Richardson estimate of the converged value:

    python benchmarks/convergence.py tables conv.csv [conv2.csv ...] --reference u3000a

``where`` reads the per-vertex impulse maps of sweeps' HDF5 results and says where on the head each
bite's soft impulse lands, in bands of distance from the lip centre (a refinement changes the force only
where it changes the elements), as a markdown table and optionally a bar chart:

    python benchmarks/convergence.py where lips7=ref.h5 cavity7=deep.h5 --plot where.png
"""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

#: The metrics the tables show: the summed ones meant for users, then the paper's f_t and the
#: per-vertex ones that are expected to depend on the mesh.
TABLE_METRICS = (
    "soft_impulse_n_s",
    "soft_sustained_peak_force_n",
    "soft_robust_peak_force_n",
    "soft_peak_force_n",
    "bone_impulse_n_s",
    "total_force_n",
    "peak_force_n",
    "peak_vertex_load_n",
    "peak_pressure_kpa",
)
PARAMS = ("entry_angle_deg", "insertion_depth_mm", "exit_angle_deg", "exit_depth_mm")
CONFIG = Path(__file__).resolve().parents[1] / "sweeps" / "convergence.toml"


def _run_one(
    config: Path,
    head: Path,
    timestep_s: float,
    engine: str,
    timeout_s: int,
    log_dir: Path,
    workers: int,
    settings: tuple[str, ...] = (),
) -> pd.DataFrame:
    from mjxbite import store

    variant = "".join(f"_{re.sub(r'[^A-Za-z0-9.]+', '', s.split('=', 1)[1])}" for s in settings)
    tag = f"{head.name}_dt{timestep_s:g}_{engine}{variant}"
    results = Path("/tmp") / f"conv_{tag}.h5"
    command = [
        sys.executable,
        *("-m", "mjxbite.sweep", str(config), "--engine", engine, "--strict-engine"),
        *("--set", f'head.source="{head.resolve()}"', "--set", f"scene.timestep_s={timestep_s!r}"),
        *("--out", str(results), "--force", "--no-progress", "--no-report"),
        *(arg for setting in settings for arg in ("--set", setting)),
    ]
    if engine == "cpu":
        command += ["--set", f"run.workers={workers}"]
    start = time.perf_counter()
    with open(log_dir / f"conv_{tag}.log", "w") as log:
        done = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT, timeout=timeout_s, check=False)
    wall_s = time.perf_counter() - start
    frame = store.load(results)
    info = json.loads((head / "head.json").read_text())
    text = (log_dir / f"conv_{tag}.log").read_text()
    stepping = re.search(r"stepping ([0-9.]+) s", text)
    return frame.assign(
        head=head.name,
        nvertex=int(info["nvertex"]),
        timestep_s=timestep_s,
        engine=engine,
        settings=" ".join(settings),
        wall_s=wall_s,
        stepping_s=float(stepping.group(1)) if stepping else np.nan,
        returncode=done.returncode,
    )


def run(args: argparse.Namespace) -> int:
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    timesteps = [float(x) for x in args.timesteps.split(",")]
    log_dir = Path(args.log_dir)
    log_dir.mkdir(parents=True, exist_ok=True)
    for head in map(Path, args.heads):
        for timestep_s in timesteps:
            try:
                frame = _run_one(
                    Path(args.config),
                    head,
                    timestep_s,
                    args.engine,
                    args.timeout_s,
                    log_dir,
                    args.workers,
                    tuple(args.set),
                )
            except Exception as exc:  # a head that fails is reported; the others still run
                print(f"{head.name} dt {timestep_s:g}: {type(exc).__name__}: {exc}", flush=True)
                continue
            frame.to_csv(out, mode="a", header=not out.exists())
            ok = int((frame["status"] == "ok").sum())
            print(
                f"{head.name:>10} {frame['nvertex'].iloc[0]:5d} v dt {timestep_s:g}: {ok}/{len(frame)} ok,"
                f" {frame['wall_s'].iloc[0]:6.1f} s, soft impulse sum {frame['soft_impulse_n_s'].sum():8.1f} N s",
                flush=True,
            )
    return 0


def _richardson(h: np.ndarray, values: np.ndarray) -> tuple[float, float, float]:
    """Converged value, observed order and the estimate's error from the three finest (h, value) pairs.

    h is the element size (nvertex ** -1/3); with values f1, f2, f3 at sizes h1 < h2 < h3 the order p
    solves (f3 - f2) / (f2 - f1) = (h3^p - h2^p) / (h2^p - h1^p), found by bisection; the error is the
    distance of the estimate from the finest value (Roache's grid-convergence index without its safety
    factor). NaN where the three values are not monotone (no asymptotic range)."""
    order = np.argsort(h)[:3]
    (h1, h2, h3), (f1, f2, f3) = h[order], values[order]
    if not (f1 - f2) * (f2 - f3) > 0:
        return np.nan, np.nan, np.nan
    target = (f3 - f2) / (f2 - f1)
    lo, hi = 0.05, 8.0
    ratio = lambda p: (h3**p - h2**p) / (h2**p - h1**p)  # noqa: E731
    if not (ratio(lo) - target) * (ratio(hi) - target) < 0:
        return np.nan, np.nan, np.nan
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if (ratio(mid) - target) * (ratio(lo) - target) > 0 else (lo, mid)
    p = 0.5 * (lo + hi)
    converged = f1 + (f1 - f2) / ((h2 / h1) ** p - 1.0)
    return float(converged), float(p), float(abs(converged - f1))


def tables(args: argparse.Namespace) -> int:
    from scipy.stats import spearmanr

    frame = pd.concat([pd.read_csv(path) for path in args.csv], ignore_index=True)
    settings = frame.get("settings", pd.Series("", index=frame.index)).astype(object).fillna("")
    frame["run"] = (
        frame["head"]
        + np.where(
            frame.groupby("head")["timestep_s"].transform("nunique") > 1,
            " dt " + frame["timestep_s"].map(lambda t: f"{1e3 * t:g} ms"),
            "",
        )
        + np.where(frame["engine"].nunique() > 1, " " + frame["engine"], "")
        + np.where(settings != "", " [" + settings + "]", "")
    )
    frame = frame[frame["status"] == "ok"]
    reference = args.reference or frame.loc[frame["nvertex"].idxmax(), "run"]
    ref = frame[frame["run"] == reference].set_index(list(PARAMS))
    lines = [f"reference run: {reference} (ok bites only; sums over the bites every run finished)", ""]
    runs = frame.groupby("run", sort=False)
    common = set(ref.index)
    for _, group in runs:
        common &= set(group.set_index(list(PARAMS)).index)
    if args.without_bone_contact:
        # The spoon pinching tissue against bone measures the pinched layer's elements, not the bite.
        common &= set(ref.index[ref["bone_contact_s"] == 0])
        lines[0] += "; only the bites without bone contact in the reference run"
    common = sorted(common)
    for metric in args.metrics.split(","):
        if metric not in frame.columns:  # a CSV of an older mjxbite, before the metric existed
            lines += [f"### {metric}", "", "not in these CSVs", ""]
            continue
        lines += [
            f"### {metric}",
            "",
            "| run | vertices | dt (ms) | panel sum | vs reference | Spearman | wall (s) |",
        ]
        lines += ["|---|---|---|---|---|---|---|"]
        ref_values = ref.loc[common, metric]
        for name, group in runs:
            values = group.set_index(list(PARAMS)).loc[common, metric]
            total, ref_total = values.sum(), ref_values.sum()
            rho = spearmanr(values, ref_values).statistic if len(common) > 2 else np.nan
            change = f"{100 * (total / ref_total - 1):+.1f}%" if ref_total else "-"  # none in the reference
            lines.append(
                f"| {name} | {group['nvertex'].iloc[0]} | {1e3 * group['timestep_s'].iloc[0]:g} | {total:.4g}"
                f" | {change} | {rho:.2f} | {group['wall_s'].iloc[0]:.0f} |"
            )
        uniform = frame[frame["head"].str.match(args.uniform)].groupby("run")
        if uniform.ngroups >= 3:
            sizes = uniform["nvertex"].first().to_numpy(float) ** (-1.0 / 3.0)
            sums = np.array([g.set_index(list(PARAMS)).loc[common, metric].sum() for _, g in uniform])
            converged, p, err = _richardson(sizes, sums)
            if np.isfinite(converged):
                lines += [
                    "",
                    f"Richardson over the three finest uniform heads: {converged:.4g} (order {p:.2f}, "
                    f"{100 * err / abs(converged):.0f}% from the finest)",
                ]
            else:
                lines += [
                    "",
                    "Richardson: the three finest uniform heads are not monotone (no asymptotic range)",
                ]
        lines.append("")
    text = "\n".join(lines)
    print(text)
    if args.markdown:
        Path(args.markdown).write_text(text + "\n")
    return 0


def where(args: argparse.Namespace) -> int:
    from mjxbite import store

    edges = [0.0, *(float(x) for x in args.bands_mm.split(",")), np.inf]
    names = [
        f"{a:g}-{b:g} mm" if np.isfinite(b) else f"> {a:g} mm"
        for a, b in zip(edges[:-1], edges[1:], strict=True)
    ]
    rows = []
    for labelled in args.results:
        label, _, path = labelled.rpartition("=")
        frame, maps = store.load(path), store.load_maps(path)
        distance_mm = 1000.0 * np.linalg.norm(maps["vertices"], axis=1)  # mouth frame: the lip centre at 0
        band = np.digitize(distance_mm, edges[1:-1])
        for i, bite in enumerate(frame[list(PARAMS)].itertuples(index=False)):
            if frame["status"].iloc[i] != "ok":
                continue
            impulse = np.bincount(band, weights=maps["vertex_impulse_n_s"][i], minlength=len(names))
            rows.append(
                {
                    "bite": "/".join(f"{v:g}" for v in bite),
                    "head": label or Path(path).stem,
                    **dict(zip(names, impulse, strict=True)),
                }
            )
    table = pd.DataFrame(rows)
    if not table.empty:  # the bites every head finished, so that the heads are compared bite for bite
        table = table[table.groupby("bite")["head"].transform("nunique") == table["head"].nunique()]
    if table.empty:
        print("no finished bites in these results")
        return 1
    table["total"] = table[names].sum(axis=1)
    lines = ["| bite | head | " + " | ".join(names) + " | total (N s) |", "|---" * (len(names) + 3) + "|"]
    lines += [
        f"| {r['bite']} | {r['head']} | "
        + " | ".join(f"{r[n]:.1f}" for n in names)
        + f" | {r['total']:.1f} |"
        for r in table.to_dict("records")
    ]
    print("\n".join(lines))
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        heads = list(dict.fromkeys(table["head"]))
        bites = list(dict.fromkeys(table["bite"]))
        width = 0.8 / len(heads)
        colours = plt.get_cmap("viridis")(np.linspace(0.1, 0.9, len(names)))
        fig, ax = plt.subplots(figsize=(max(5.5, 1.6 + 1.4 * len(bites)), 4.2))
        for k, head in enumerate(heads):
            part = table[table["head"] == head].set_index("bite").reindex(bites)
            bottom = np.zeros(len(bites))
            x = np.arange(len(bites)) + (k - (len(heads) - 1) / 2) * width
            for n, colour in zip(names, colours, strict=True):
                ax.bar(
                    x,
                    part[n].fillna(0),
                    width * 0.95,
                    bottom=bottom,
                    color=colour,
                    label=n if k == 0 else None,
                    edgecolor="black",
                    linewidth=0.3,
                )
                bottom += part[n].fillna(0).to_numpy()
            for at, top in zip(x, bottom, strict=True):
                ax.text(at, top, head, rotation=90, ha="center", va="bottom", fontsize=7)
        ax.set_xticks(np.arange(len(bites)), bites)
        ax.set(
            xlabel="bite (entry angle / depth / exit angle / exit depth)",
            ylabel="soft-tissue impulse (N s)",
            title="Where the soft impulse lands",
        )
        ax.legend(
            fontsize=7,
            title="from the lip centre",
            title_fontsize=7,
            loc="upper left",
            bbox_to_anchor=(1.01, 1),
        )
        ax.margins(y=0.18)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=130)
        print(f"wrote {args.plot}")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = parser.add_subparsers(dest="command", required=True)
    runner = sub.add_parser("run", help="sweep the panel for each head and timestep")
    runner.add_argument("heads", nargs="+", help="head folders")
    runner.add_argument("--engine", default="warp", choices=("warp", "cpu"))
    runner.add_argument("--config", default=str(CONFIG), help="the panel's sweep config")
    runner.add_argument("--timesteps", default="5e-4", help="comma-separated timesteps (s)")
    runner.add_argument("--timeout-s", type=int, default=1800, help="limit for one head's sweep")
    runner.add_argument(
        "--workers", type=int, default=12, help="C MuJoCo threads (engine cpu; 0 = all cores)"
    )
    runner.add_argument("--out", required=True, help="CSV to append to")
    runner.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="a config override for every run (e.g. scene.spoon='\"soup\"'), kept in the CSV's settings column",
    )
    runner.add_argument("--log-dir", default="/tmp/conv_logs", help="one sweep log per head and timestep")
    table = sub.add_parser("tables", help="markdown tables from run CSVs")
    table.add_argument("csv", nargs="+")
    table.add_argument("--reference", help="the run the others are compared with (default: the finest)")
    table.add_argument("--metrics", default=",".join(TABLE_METRICS))
    table.add_argument("--uniform", default=r"u|v", help="regex of the uniform heads' names (Richardson)")
    table.add_argument("--markdown", help="also write the tables here")
    table.add_argument(
        "--without-bone-contact",
        action="store_true",
        help="sum and rank only the bites whose reference run never touches bone",
    )
    located = sub.add_parser("where", help="where each bite's soft impulse lands (per-vertex maps)")
    located.add_argument("results", nargs="+", metavar="[LABEL=]RESULTS.h5", help="sweep results with maps")
    located.add_argument("--bands-mm", default="30,45,60,75,90", help="band edges from the lip centre (mm)")
    located.add_argument("--plot", help="also draw the bands as stacked bars (PNG)")
    args = parser.parse_args(argv)
    return {"run": run, "tables": tables, "where": where}[args.command](args)


if __name__ == "__main__":
    raise SystemExit(main())
