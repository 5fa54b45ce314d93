"""``mjxbite warmup CONFIG``: compile every MuJoCo Warp kernel module a config's runs need, before them.

MuJoCo Warp compiles ~100-130 kernel modules on first use, 4-6 minutes on a fresh GPU machine, a cost
every new machine pays inside its first sweep. Warmup walks one step of the run the config makes (the
engine's own walk, :meth:`mjxbite.engines.warp.WarpEngine.kernel_variants`: the same modules, block
sizes and options, for every ``[[variants]]`` entry) and compiles what is not in Warp's kernel cache,
in parallel:

- on a device (``--device cuda``, or Warp's CPU device): compiled and loaded as a run would;
- ahead of time for a CUDA architecture (``--arch sm_90``), on a machine without a GPU: CUBIN files in
  the kernel cache, which a GPU machine of that architecture then loads without compiling (carry the
  cache folder, ``~/.cache/warp/<warp version>``, there: ``benchmarks/device_session.sh``).

The report gives the modules, how many were compiled and how long it took, apart from any run.
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import os
import re
import sys
import time
from dataclasses import dataclass

from mjxbite.errors import Error, handle_errors

__all__ = ["WarmupError", "WarmupReport", "config_variants", "main", "parse_arch", "warmup"]


class WarmupError(Error, ValueError):
    """A warmup that cannot be done as asked (an unknown architecture, MuJoCo Warp missing)."""


@dataclass(frozen=True)
class WarmupReport:
    """What a warmup did: for which target, how many module variants, how many compiled, how long."""

    target: str  # a device alias ("cuda:0", "cpu") or a CUDA architecture ("sm_90")
    modules: int  # module variants (a module and the block size it is launched with)
    compiled: int  # of which were not in the cache and were compiled now
    seconds: float  # the walk and the compile (no simulation)
    cache_dir: str

    def summary(self) -> str:
        """One line for the terminal."""
        return (
            f"warmup: {self.modules} MuJoCo Warp kernel module variants for {self.target}: {self.compiled} "
            f"compiled, {self.modules - self.compiled} already cached, in {self.seconds:.0f} s "
            f"(cache {self.cache_dir})"
        )


def parse_arch(text: str) -> int:
    """A CUDA architecture as Warp numbers it: ``sm_90``, ``90`` -> 90 (WarmupError otherwise)."""
    match = re.fullmatch(r"(?:sm_?)?(\d{2,3})", text.strip().lower())
    if match is None:
        raise WarmupError(f"--arch {text!r} is not a CUDA architecture: give e.g. sm_90 (H100/H200) or 80")
    return int(match.group(1))


def config_variants(cfg, engine) -> list:
    """Every kernel module variant the runs of ``cfg`` (each of its ``[[variants]]``) launch on Warp's
    current device, from ``engine``'s own walk of one step of a two-trajectory plan of the config."""
    import numpy as np

    from mjxbite.config import expand_variants
    from mjxbite.scene import scene_from_config
    from mjxbite.trajectory import plan_batch

    found: dict[tuple[int, int | None], tuple] = {}
    for sub in expand_variants(cfg):
        scene = scene_from_config(sub)
        points = np.asarray(sub.points(), dtype=np.float64)[:2]
        plan = plan_batch(points, sub.timing.to_timing(), sub.scene.timestep_s, scene.max_insertion_depth_mm)
        for module, block in engine.kernel_variants(scene, plan.select(nstep=2)):
            found[(id(module), block)] = (module, block)
    return list(found.values())


def _compile_for_arch(variants: list, arch: int, workers: int) -> int:
    """Compile every variant as CUBIN for ``sm_<arch>`` into Warp's kernel cache (where a GPU of that
    architecture looks for it); returns how many were compiled (the rest were there). Uses Warp 1.19's
    module internals (``Module._compile``), as ``../shared/tools/warp_aot_compile.py`` does."""
    import warp as wp

    def one(variant) -> bool:
        module, block_dim = variant
        block = module.options["block_dim"] if block_dim is None else block_dim
        module.get_module_hash(block)  # resolves the variant's options
        folder = os.path.join(wp.config.kernel_cache_dir, module.get_module_identifier(block))
        name = module._get_compile_output_name(None, output_arch=arch, use_ptx=False, block_dim=block)
        return bool(
            module._compile(
                None, folder, name, output_arch=arch, use_ptx=False, options=module.resolved_options[block]
            )
        )

    with cf.ThreadPoolExecutor(max(1, workers)) as pool:
        return sum(pool.map(one, variants))


def warmup(
    cfg, device: str | None = None, arch: int | None = None, workers: int | None = None
) -> WarmupReport:
    """Compile the MuJoCo Warp kernels ``cfg`` needs: on ``device`` (None: Warp's default), or, with
    ``arch``, ahead of time for that CUDA architecture without a GPU (the walk runs on the CPU device)."""
    try:
        import warp as wp

        from mjxbite.engines.warp import WarpEngine, load_variants, quiet_warp
    except ImportError as exc:
        raise WarmupError(f'warmup needs MuJoCo Warp: pip install -e ".[gpu]" ({exc})') from None
    quiet_warp()
    wp.init()
    engine = WarpEngine(device=device, precompile_workers=workers)
    t0 = time.perf_counter()
    target = wp.get_device("cpu" if arch is not None else device)
    with wp.ScopedDevice(target):
        variants = config_variants(cfg, engine)
        if arch is None:
            modules, compiled = load_variants(variants, target, engine.precompile_workers)
            name = target.alias
        else:
            modules, compiled = len(variants), _compile_for_arch(variants, arch, engine.precompile_workers)
            name = f"sm_{arch}"
    return WarmupReport(name, modules, compiled, time.perf_counter() - t0, str(wp.config.kernel_cache_dir))


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m mjxbite.warmup",
        description="Compile the MuJoCo Warp kernels a sweep config needs, before the sweep (in parallel; "
        "or ahead of time for a CUDA architecture, without a GPU).",
    )
    p.add_argument("config", help="sweep config (TOML); every [[variants]] entry is walked")
    target = p.add_mutually_exclusive_group()
    target.add_argument("--device", help="Warp device to compile and load on (default: Warp's default)")
    target.add_argument(
        "--arch", type=parse_arch, help="compile ahead of time for this CUDA architecture (sm_90: H100/H200)"
    )
    p.add_argument("--workers", type=int, metavar="N", help="compile threads (default: cores, at most 16)")
    from mjxbite.presets import add_preset_argument, add_set_argument

    add_preset_argument(p)
    add_set_argument(p)
    return p


@handle_errors
def main(argv: list[str] | None = None) -> int:
    from mjxbite.presets import command_line_config

    args = _parser().parse_args(argv)
    cfg = command_line_config(args.config, args.preset, args.set)
    report = warmup(cfg, device=args.device, arch=args.arch, workers=args.workers)
    print(report.summary())
    return 0


if __name__ == "__main__":
    sys.exit(main())
