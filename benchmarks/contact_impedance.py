"""MuJoCo Warp against C MuJoCo at several spoon-tissue contact impedances (docs/equivalence.md, "The
contact's impedance"): five whole bites on the quick timing of ``sweeps/quick.toml`` (dt 2 ms, shipped
head), each setting on each engine, one sweep each; a CSV of every bite's metrics and a table of the
engines' differences. On a machine without a GPU MuJoCo Warp runs on its CPU device (~3 min a bite):

    python benchmarks/contact_impedance.py --impedance 0.9,0.95 0.95,0.99 --out impedance.csv
    python benchmarks/contact_impedance.py --impedance 0.9,0.95 --timeconst-s 0.01 --engines cpu,warp
"""

from __future__ import annotations

import argparse
import dataclasses
import subprocess
import sys
import tempfile
from pathlib import Path

import pandas as pd

from mjxbite import store
from mjxbite.config import GridConfig, config_to_toml, load_config
from mjxbite.schema import PARAMETER_NAMES

ROOT = Path(__file__).resolve().parents[1]
#: The bites (alpha, d, beta, e): the paper's optimum, then four of sweeps/panel.toml, one touching bone.
BITES = ((90, 70, 90, 10), (100, 80, 80, 40), (80, 50, 120, 0), (110, 50, 120, 0), (90, 100, 100, 30))
COMPARED = ("soft_impulse_n_s", "soft_robust_peak_force_n", "soft_peak_force_n", "bone_impulse_n_s")


def _config(folder: Path) -> Path:
    """sweeps/quick.toml with the bites of BITES as its grid."""
    quick = load_config(ROOT / "sweeps" / "quick.toml")
    grid = GridConfig(mode="product", explicit_points=tuple(tuple(map(float, bite)) for bite in BITES))
    path = folder / "contact_impedance.toml"
    path.write_text(config_to_toml(dataclasses.replace(quick, grid=grid)))
    return path


def _sweep(
    config: Path, engine: str, dmin: float, dmax: float, timeconst_s: float, out: Path
) -> pd.DataFrame:
    sets = [
        f"scene.tissue_contact_dmin={dmin}",
        f"scene.tissue_contact_dmax={dmax}",
        f"scene.tissue_contact_timeconst_s={timeconst_s}",
    ]
    command = [sys.executable, "-m", "mjxbite.sweep", str(config), "--engine", engine]
    command += [arg for s in sets for arg in ("--set", s)]
    command += ["--out", str(out), "--force", "--no-progress", "--no-report"]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    frame = store.load(out)
    return frame.assign(engine=engine, dmin=dmin, dmax=dmax, timeconst_s=timeconst_s)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--impedance", nargs="+", default=["0.9,0.95", "0.95,0.99"], help="DMIN,DMAX ...")
    parser.add_argument("--timeconst-s", type=float, default=0.02)
    parser.add_argument("--engines", default="cpu,warp", help="the first is the reference")
    parser.add_argument("--out", default="contact_impedance.csv")
    args = parser.parse_args(argv)
    engines = args.engines.split(",")
    frames = []
    with tempfile.TemporaryDirectory() as tmp:
        config = _config(Path(tmp))
        for text in args.impedance:
            dmin, dmax = map(float, text.split(","))
            for engine in engines:
                out = Path(tmp) / f"{engine}_{dmin}_{dmax}.h5"
                frames.append(_sweep(config, engine, dmin, dmax, args.timeconst_s, out))
    table = pd.concat(frames, ignore_index=True)
    table.to_csv(args.out, index=False, float_format="%.6g")
    keys = ["dmin", "dmax", *PARAMETER_NAMES]
    reference = table[table["engine"] == engines[0]].set_index(keys)
    for engine in engines[1:]:
        other = table[table["engine"] == engine].set_index(keys)
        change = 100 * (other[list(COMPARED)] / reference[list(COMPARED)] - 1)
        print(f"{engine} against {engines[0]}, % (timeconst {args.timeconst_s:g} s):")
        print(change.round(1).to_string())
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
