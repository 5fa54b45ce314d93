"""Do the skin tendons near the lips set a build's forces? Scale the stiffness and damping of every skin
tendon within ``--radius-mm`` of the lip centre by ``--factor`` and run docs/convergence.md's three bites
(``sweeps/three_bites.toml``: quick timing, dt 1 ms, CG 200; C MuJoCo, one thread), one JSON line out:

    python benchmarks/near_lip_tendons.py HEAD_DIR --radius-mm 40 --factor 0.54 >> near_lip.jsonl

The scene is compiled from the scaled head directly (``scene_from_config(cfg, head=...)``): the config's
tendon material, which would set every tendon again, is applied before the scaling.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from mjxbite.config import load_config, with_overrides
from mjxbite.engines.cpu import CpuEngine
from mjxbite.head.build import BuiltHead
from mjxbite.scene import head_from_config, scene_from_config
from mjxbite.sweep import simulate_points


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("head", help="head folder")
    parser.add_argument("--radius-mm", type=float, default=40.0)
    parser.add_argument("--factor", type=float, required=True)
    args = parser.parse_args(argv)
    config = Path(__file__).resolve().parents[1] / "sweeps" / "three_bites.toml"
    cfg = with_overrides(load_config(config), {"head.source": args.head})
    head = head_from_config(cfg)
    spec = head.spec()
    scaled = 0
    for tendon in spec.tendons:
        # a skin tendon's site sits on its vertex body, whose position is in the mouth frame
        if (
            tendon.name.startswith("skin_")
            and np.linalg.norm(spec.site(tendon.name).parent.pos) < args.radius_mm / 1e3
        ):
            tendon.stiffness = [tendon.stiffness[0] * args.factor, 0.0, 0.0]
            tendon.damping = [tendon.damping[0] * args.factor, 0.0, 0.0]
            scaled += 1
    scene = scene_from_config(cfg, head=BuiltHead(spec.to_xml(), head.info, head.surface, head.tets))
    start = time.perf_counter()
    batch = simulate_points(cfg, scene, CpuEngine(workers=1), cfg.points())
    row = {
        "head": Path(args.head).name,
        "radius_mm": args.radius_mm,
        "factor": args.factor,
        "scaled_tendons": scaled,
        "soft_impulse_n_s": [round(float(x), 2) for x in batch.metrics["soft_impulse_n_s"]],
        "status": [int(s) for s in batch.status],
        "wall_s": round(time.perf_counter() - start),
    }
    print(json.dumps(row))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
