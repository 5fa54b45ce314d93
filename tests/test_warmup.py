"""``mjxbite warmup``: after it, a run of the same config compiles no Warp kernel module.

Each command runs in its own process on a kernel cache of its own: a copy of this machine's cache with
the modules of MuJoCo Warp's per-world reset taken out (launched only inside the refill's conditional
branch, which a walk must enter), so the warmup has something to compile and the run finds only what
the warmup left there.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from mjxbite.warmup import WarmupError, parse_arch
from mjxbite.warmup import main as warmup_main

CONFIG = "sweeps/quick.toml"
ROOT = Path(__file__).resolve().parents[1]

#: Runs two steps of the config on Warp's CPU device and prints how many modules Warp compiled meanwhile.
RUN_AND_COUNT = """
import sys
import numpy as np
from warp._src.context import Module
from mjxbite.config import load_config
from mjxbite.engines.warp import WarpEngine
from mjxbite.scene import scene_from_config
from mjxbite.trajectory import plan_batch

compiled = []
real = Module._compile
def counting(self, *args, **kwargs):
    did = real(self, *args, **kwargs)
    if did:
        compiled.append(self.name)
    return did
Module._compile = counting
cfg = load_config(sys.argv[1])
scene = scene_from_config(cfg)
points = np.asarray(cfg.points(), dtype=np.float64)[:2]
plan = plan_batch(points, cfg.timing.to_timing(), cfg.scene.timestep_s, scene.max_insertion_depth_mm)
batch = WarpEngine(device="cpu").run(scene, plan.select(nstep=2))
assert batch.status.tolist() == [1, 1], batch.messages
print("compiled during the run:", len(compiled), compiled)
"""


def test_parse_arch():
    assert parse_arch("sm_90") == parse_arch("90") == parse_arch("SM90") == 90
    with pytest.raises(WarmupError, match="sm_90"):
        parse_arch("hopper")


def test_set_overrides_reach_the_config_the_warmup_walks(capsys):
    """``--set`` applies as the sweep's does (the kernels of the run the user will start), and a bad one
    is a one-line error naming the key, before anything compiles."""
    assert warmup_main([str(ROOT / CONFIG), "--set", 'scene.tier="rigd"', "--arch", "sm_90"]) == 2
    err = capsys.readouterr().err
    assert "'scene.tier' must be one of" in err and "did you mean 'rigid'" in err, err


def test_after_warmup_a_run_compiles_nothing(tmp_path):
    pytest.importorskip("mujoco_warp")
    import warp as wp

    wp.config.quiet = True
    wp.init()
    cache = tmp_path / "warp" / wp.config.version
    shutil.copytree(wp.config.kernel_cache_dir, cache)
    taken = list(cache.glob("wp_reset_data_*"))  # small modules, launched only when a world is refilled
    assert taken, "the run's modules are not in this machine's cache: run a warp test first"
    for folder in taken:
        shutil.rmtree(folder)
    env = {**os.environ, "WARP_CACHE_PATH": str(tmp_path / "warp"), "PYTHONPATH": str(ROOT)}

    def run(*args: str) -> str:
        res = subprocess.run([sys.executable, *args], cwd=ROOT, env=env, capture_output=True, text=True)
        assert res.returncode == 0, res.stderr[-3000:]
        return res.stdout

    out = run("-m", "mjxbite.cli", "warmup", CONFIG, "--device", "cpu")
    found = re.search(r"warmup: (\d+) MuJoCo Warp kernel module variants for cpu: (\d+) compiled", out)
    assert found is not None, out
    assert int(found.group(1)) > 50 and int(found.group(2)) >= 1, out
    assert str(cache) in out, "the report names the cache it filled"
    out = run("-c", RUN_AND_COUNT, CONFIG)
    assert "compiled during the run: 0 " in out, out
