"""Do the skin tendons near the lips set a build's forces? Change the skin tendons chosen by their bone and
their distance from the lip centre, then run docs/convergence.md's three bites
(``sweeps/three_bites.toml``: quick timing, dt 1 ms, CG 200; C MuJoCo, one thread), one JSON line out.

Scale the stiffness and damping of every skin tendon within 40 mm of the lip centre:

    python benchmarks/near_lip_tendons.py HEAD_DIR --radius-mm 40 --factor 0.54 >> near_lip.jsonl

Remove the mandible's tendons within 30 mm (its grip on the tissue at the lips), or 48 of those beyond
40 mm (as many fewer tendons, the grip at the lips kept); the bone's total stiffness and damping are
shared again among its remaining tendons (the head's tendon material set again, ``per_bone_total`` as
built):

    python benchmarks/near_lip_tendons.py HEAD_DIR --bone mandible --radius-mm 30 --remove all
    python benchmarks/near_lip_tendons.py HEAD_DIR --bone mandible --radius-mm 40 --beyond --remove 48

The scene is compiled from the changed head directly (``scene_from_config(cfg, head=...)``): the config's
tendon material, which would set every tendon again, is applied before the change.
"""

from __future__ import annotations

import argparse
import json
import time
from collections import Counter
from pathlib import Path

import numpy as np

from mjxbite.config import load_config, with_overrides
from mjxbite.engines.cpu import CpuEngine
from mjxbite.head.build import BuiltHead
from mjxbite.head.skinning import TendonMaterial, set_tendon_material, tendon_bones
from mjxbite.scene import head_from_config, scene_from_config
from mjxbite.sweep import simulate_points


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("head", help="head folder")
    parser.add_argument("--radius-mm", type=float, default=40.0)
    parser.add_argument("--beyond", action="store_true", help="choose the tendons beyond the radius")
    parser.add_argument("--bone", default="any", help="the anchors' body (skull, mandible) or any")
    action = parser.add_mutually_exclusive_group(required=True)
    action.add_argument("--factor", type=float, help="scale the chosen tendons' stiffness and damping")
    action.add_argument("--remove", help="'all' or how many of the chosen tendons to delete (at random)")
    parser.add_argument("--seed", type=int, default=0, help="which tendons --remove N deletes")
    args = parser.parse_args(argv)
    config = Path(__file__).resolve().parents[1] / "sweeps" / "three_bites.toml"
    cfg = with_overrides(load_config(config), {"head.source": args.head})
    head = head_from_config(cfg)
    spec = head.spec()
    bone_of = tendon_bones(spec)
    changed = 0
    for bone in sorted(set(bone_of.values())):
        if args.bone not in ("any", bone):
            continue
        # a skin tendon's site sits on its vertex body, whose position is in the mouth frame
        chosen = [
            spec.tendon(name)
            for name, of in bone_of.items()
            if of == bone
            and (np.linalg.norm(spec.site(name).parent.pos) < args.radius_mm / 1e3) != args.beyond
        ]
        if args.factor is not None:
            for tendon in chosen:
                tendon.stiffness = [tendon.stiffness[0] * args.factor, 0.0, 0.0]
                tendon.damping = [tendon.damping[0] * args.factor, 0.0, 0.0]
            changed += len(chosen)
            continue
        if args.remove != "all":
            pick = np.random.default_rng(args.seed).permutation(len(chosen))[: int(args.remove)]
            chosen = [chosen[k] for k in sorted(pick)]
        for tendon in chosen:
            spec.delete(tendon)
        changed += len(chosen)
    if args.remove is not None:
        set_tendon_material(spec, TendonMaterial(**head.info["tendon"]))
    scene = scene_from_config(cfg, head=BuiltHead(spec.to_xml(), head.info, head.surface, head.tets))
    start = time.perf_counter()
    batch = simulate_points(cfg, scene, CpuEngine(workers=1), cfg.points())
    row = {
        "head": Path(args.head).name,
        "radius_mm": args.radius_mm,
        "beyond": args.beyond,
        "bone": args.bone,
        "factor": args.factor,
        "remove": args.remove,
        "seed": args.seed,
        "changed_tendons": changed,
        "tendons": dict(sorted(Counter(tendon_bones(spec).values()).items())),
        "soft_impulse_n_s": [round(float(x), 2) for x in batch.metrics["soft_impulse_n_s"]],
        "status": [int(s) for s in batch.status],
        "wall_s": round(time.perf_counter() - start),
    }
    print(json.dumps(row))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
