#!/usr/bin/env bash
# GPU runs on the lent device machine (see ../shared/docs/device.md and docs/performance.md).
# The wheels travel in pieces (.wchunks/, .whl/, .wsmall/, all git-ignored) and are installed into
# /tmp/site, which survives between calls while the machine stays warm.
#
#   bash benchmarks/device_session.sh stash            # calls 1 and 2 (carry .wcall1, .wcall2): copy the pieces
#   bash benchmarks/device_session.sh install smoke bench   # call 3 (carry .wcall3): assemble, install, measure
#   bash benchmarks/device_session.sh full             # the 600-trajectory grid as one batch
#   bash benchmarks/device_session.sh cache-out        # the compiled Warp kernels, back in 15 MB pieces
#   bash benchmarks/device_session.sh grid-a / grid-b / spread   # the grid twice: run-to-run spread
#   bash benchmarks/device_session.sh panel            # the 12-bite panel on MuJoCo Warp and C MuJoCo
#   bash benchmarks/device_session.sh studies          # sweeps/options_*.toml: each bite option's studies
#   CONV_GPU="HEAD ..." CONV_CPU="HEAD ..." bash benchmarks/device_session.sh conv
#                     # docs/convergence.md: sweeps/convergence.toml per head on MuJoCo Warp (one head after
#                     # another) and, side by side, on C MuJoCo over the machine's cores; timesteps in
#                     # CONV_GPU_DT / CONV_CPU_DT (default 5e-4), one override for both in CONV_SET;
#                     # CSVs and a log tarball come back
#
# cache-in (first on a fresh machine) unpacks pieces carried in .wcache/ so that the kernels compiled
# on an earlier machine of the same GPU architecture load from the cache instead of compiling again.
#
# Every step logs to $OUT (the device tool brings that folder back).
set -u
OUT=${OUT:-/tmp/out}
mkdir -p "$OUT"
export PYTHONPATH=/tmp/site:$PWD

for step in "$@"; do
  case "$step" in
    stash)
      mkdir -p /tmp/stash && cp .wcall*/* .wchunks/* .whl/* .wsmall/* /tmp/stash/ 2>/dev/null
      ls /tmp/stash | wc -l ;;
    install)
      mkdir -p /tmp/stash /tmp/site && cp .wcall*/* .wchunks/* .whl/* .wsmall/* /tmp/stash/ 2>/dev/null
      (cd /tmp/stash && if ls warpso.part* >/dev/null 2>&1; then
          # warp-lang repacked with xz (warp.so alone, and the rest less its examples and tests): 98 MB
          # instead of the wheel's 149 MB, so that the wheels travel in three calls
          cat warpso.part* | python3 -c "import lzma, shutil, sys; shutil.copyfileobj(lzma.open(sys.stdin.buffer), sys.stdout.buffer)" > warp.so \
            && python3 -c "import tarfile; tarfile.open('warprest.tar.xz').extractall('/tmp/site', filter='tar')" \
            && mv warp.so /tmp/site/warp/bin/warp.so && rm -f warpso.part* warprest.tar.xz \
            && echo "warp.so sha256 $(sha256sum /tmp/site/warp/bin/warp.so | cut -c1-64) expected $(cat warp.so.sha256)"
        else
          cat warp.part00 warp.part01 warp.part02 > warp_lang-1.19.0-py3-none-manylinux_2_28_x86_64.whl && rm -f warp.part0*
        fi && python3 -m pip install -q --no-index --no-deps --no-compile --target /tmp/site ./*.whl) 2>&1 | tail -3
      nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv | tee "$OUT/gpu.txt"
      python3 -c "import mujoco, mujoco_warp, warp, jax; print('mujoco', mujoco.__version__, 'warp', warp.__version__, 'jax', jax.__version__, jax.devices())" 2>&1 | tail -2 ;;
    cache-in)
      if ls .wcache/wcache.part* >/dev/null 2>&1; then
        mkdir -p ~/.cache && cat .wcache/wcache.part* | tar -C ~/.cache -xzf - && du -sh ~/.cache/warp
      fi ;;
    cache-out)
      tar -C ~/.cache -czf - warp | split -b 15m -d - "$OUT/wcache.part" && ls -la "$OUT" | grep wcache ;;
    smoke)
      python3 benchmarks/bench_batch.py --tier mocap --engines warp --batch-sizes 2 --steps 300 --reference 2 \
        --cpu-batch 2 --out "$OUT/smoke.json" 2>&1 | grep -v "^Module" | tee "$OUT/smoke.log" | tail -4 ;;
    bench)
      python3 benchmarks/bench_batch.py --tier mocap --engines warp --batch-sizes 64,600,2048 --steps 1500 \
        --solver 50:1e-8,25:1e-8,20:1e-6 --reference 4 --out "$OUT/bench_soft.json" 2>&1 \
        | tee "$OUT/bench_soft.log" | grep -E "world-steps|not run|wrote" ;;
    bench-rigid)
      python3 benchmarks/bench_batch.py --tier rigid --engines mjx,warp --batch-sizes 64,1024,4096 --steps 1500 \
        --reference 4 --out "$OUT/bench_rigid.json" 2>&1 | tee "$OUT/bench_rigid.log" \
        | grep -E "world-steps|not run|skipped|wrote" ;;
    full)
      # The results file (hundreds of MB of traces) stays on the machine; its layout, table and report
      # summary come back.
      /usr/bin/time -v python3 -m mjxbite.sweep sweeps/full_factorial.toml --engine warp --strict-engine \
        --out /tmp/full_factorial.h5 --force --no-progress --report /tmp/report 2>&1 | tee "$OUT/full.log" | tail -25
      python3 benchmarks/store_layout.py /tmp/full_factorial.h5 --csv "$OUT/full_metrics.csv" > "$OUT/full_layout.txt"
      tail -1 "$OUT/full_layout.txt"; ls -la /tmp/full_factorial.h5
      cp /tmp/report/index.md "$OUT/report_index.md" 2>/dev/null
      cp /tmp/report/force_over_time.png "$OUT/" 2>/dev/null ;;
    full-25)
      /usr/bin/time -v python3 -m mjxbite.sweep sweeps/full_factorial.toml --engine warp --strict-engine \
        --set scene.iterations=25 --out /tmp/full_factorial_cg25.h5 --force --no-progress --no-report 2>&1 \
        | tee "$OUT/full25.log" | tail -12
      python3 benchmarks/store_layout.py /tmp/full_factorial_cg25.h5 --csv "$OUT/full25_metrics.csv" | tail -1 ;;
    grid-a|grid-b)
      # The full grid twice on one GPU: the run-to-run spread behind mjxbite.ranking's ties.
      run=${step#grid-}
      /usr/bin/time -v python3 -m mjxbite.sweep sweeps/full_factorial.toml --engine warp --strict-engine \
        --out /tmp/ff_$run.h5 --force --no-progress --no-report 2>&1 | tee "$OUT/grid_$run.log" | tail -14
      python3 benchmarks/store_layout.py /tmp/ff_$run.h5 --csv "$OUT/grid_$run.csv" | tail -1 ;;
    spread)
      python3 benchmarks/run_to_run.py /tmp/ff_a.h5 /tmp/ff_b.h5 --json "$OUT/spread.json" | tee "$OUT/spread.txt" ;;
    panel)
      # The twelve-bite panel on MuJoCo Warp and on C MuJoCo (the machine's cores), same head.
      python3 -m mjxbite.sweep sweeps/panel.toml --engine warp --strict-engine --out /tmp/panel_warp.h5 \
        --force --no-progress --no-report 2>&1 | tee "$OUT/panel_warp.log" | tail -8
      python3 -m mjxbite.sweep sweeps/panel.toml --engine cpu --set run.workers=12 --out /tmp/panel_cpu.h5 \
        --force --no-progress --no-report 2>&1 | tee "$OUT/panel_cpu.log" | tail -8
      python3 benchmarks/compare_results.py /tmp/panel_cpu.h5 /tmp/panel_warp.h5 | tee "$OUT/panel_compare.txt" ;;
    studies)
      # The bite-semantics issue's item 8: the entry and exit studies for the default bite and each
      # option varied from it (sweeps/options_*.toml, one file per variant), the exit also at 90/50.
      for study in entry exit exit50; do
        sets=(); cfg=sweeps/options_$study.toml
        [ "$study" = exit50 ] && { cfg=sweeps/options_exit.toml; sets=(--set "grid.insertion_depth_mm=[50]"); }
        python3 -m mjxbite.sweep "$cfg" "${sets[@]}" --engine warp --strict-engine --out "/tmp/options_$study.h5" \
          --force --no-progress --no-report 2>&1 | tee "$OUT/options_$study.log" | grep -E "results:|error"
        for f in /tmp/options_$study*.h5; do
          python3 benchmarks/store_layout.py "$f" --csv "$OUT/$(basename "$f" .h5).csv" | tail -1
        done
      done ;;
    conv)
      tag=${CONV_TAG:-conv}
      # CONV_SET: one config override for every run of the step (e.g. scene.spoon=\"soup\")
      sets=(); [ -n "${CONV_SET:-}" ] && sets=(--set "$CONV_SET")
      if [ -n "${CONV_GPU:-}" ]; then
        timeout "${CONV_LIMIT_S:-540}" python3 benchmarks/convergence.py run --engine warp --timesteps "${CONV_GPU_DT:-5e-4}" \
          "${sets[@]}" --out "$OUT/${tag}_warp.csv" --log-dir /tmp/conv_logs $CONV_GPU > "$OUT/${tag}_warp.txt" 2>&1 &
      fi
      if [ -n "${CONV_CPU:-}" ]; then
        timeout "${CONV_LIMIT_S:-540}" python3 benchmarks/convergence.py run --engine cpu --timesteps "${CONV_CPU_DT:-5e-4}" \
          "${sets[@]}" --out "$OUT/${tag}_cpu.csv" --log-dir /tmp/conv_logs $CONV_CPU > "$OUT/${tag}_cpu.txt" 2>&1 &
      fi
      wait
      tar -C /tmp -czf "$OUT/${tag}_logs.tgz" conv_logs
      cat "$OUT/${tag}"_*.txt ;;
    equiv)
      python3 -m pytest -q -m gpu -p no:cacheprovider tests/ 2>&1 | tee "$OUT/equiv_gpu.log" | tail -15 ;;
    *)
      echo "unknown step $step" ;;
  esac
done
