#!/usr/bin/env bash
# GPU runs on the lent device machine (see ../shared/docs/device.md and docs/performance.md).
# The packages travel in two calls' carry (.wcall1/, .wcall2/, both git-ignored; benchmarks/device_carry.sh builds them): warp-lang's warp.so in xz
# pieces (warpso.part*) and the rest of it (warprest.tar.xz), and mujoco, mujoco-mjx, mujoco-warp and trimesh
# unpacked from their wheels into one site.tar.xz (12 MB against the wheels' 20); the machine's image already
# has numpy, h5py, pandas, matplotlib, tqdm, JAX, absl and etils. Head folders for a call travel as
# heads.tar.xz (into /tmp/heads). /tmp survives between calls while the machine stays warm (30 s):
#
#   bash benchmarks/device_session.sh stash            # call 1 (carry .wcall1)
#   bash benchmarks/device_session.sh install cache-in equiv ...   # call 2 (carry .wcall2, .wcache)
#   bash benchmarks/device_session.sh full             # the 600-trajectory grid as one batch (FULL_WORLDS="0 300")
#   bash benchmarks/device_session.sh cache-out        # the compiled Warp kernels, back in 15 MB pieces
#   bash benchmarks/device_session.sh warm-bg ...      # compile WARM_CONFIG's kernels beside the next steps
#   bash benchmarks/device_session.sh grid-a / grid-b / spread   # the grid twice: run-to-run spread
#   bash benchmarks/device_session.sh panel            # the 12-bite panel on MuJoCo Warp and C MuJoCo
#   PANEL_VARS="cg10:scene.iterations=10 ..." bash benchmarks/device_session.sh panel-var   # after panel
#   bash benchmarks/device_session.sh studies          # sweeps/options_*.toml: each bite option's studies
#   CONV_GPU="HEAD ..." CONV_CPU="HEAD ..." bash benchmarks/device_session.sh conv
#                     # docs/convergence.md: sweeps/convergence.toml per head on MuJoCo Warp (one head after
#                     # another) and, side by side, on C MuJoCo over the machine's cores; timesteps in
#                     # CONV_GPU_DT / CONV_CPU_DT (default 5e-4), overrides for both in CONV_SET
#                     # ("KEY=VALUE[+KEY=VALUE]", e.g. scene.iterations=200+head.elastic_model=\"stvk\");
#                     # CSVs and a log tarball come back
#   CONV_GPU="HEAD HEAD@2e-3 ..." CONV_GPU_DT=1e-3,5e-4 CONV_PAR=4 bash benchmarks/device_session.sh conv-par
#                     # every (head, timestep) pair its own sweep (HEAD@DT: that timestep only), 4 at once
#
# cache-in (first on a fresh machine) unpacks pieces carried in .wcache/ so that the kernels compiled
# on an earlier machine of the same GPU architecture load from the cache instead of compiling again.
#
# Every step logs to $OUT (the device tool brings that folder back, at most 8 files of it): with
# PACK=$OUT/NAME.tgz the steps log to /tmp/results instead, packed into that one tarball after each
# step, so that a call taken back midway still returns what finished.
set -u
OUT=${OUT:-/tmp/out}
PACK=${PACK:-}
[ -n "$PACK" ] && OUT=/tmp/results/$(basename "$PACK" .tgz)
mkdir -p "$OUT"
export PYTHONPATH=/tmp/site:$PWD

source "$(dirname "$0")/sets_of.sh"

for step in "$@"; do
  case "$step" in
    stash)
      mkdir -p /tmp/stash && cp .wcall*/* /tmp/stash/
      ls /tmp/stash | wc -l ;;
    install)
      mkdir -p /tmp/stash /tmp/site && cp .wcall*/* /tmp/stash/ 2>/dev/null
      (cd /tmp/stash && cat warpso.part* | python3 -c "import lzma, shutil, sys; shutil.copyfileobj(lzma.open(sys.stdin.buffer), sys.stdout.buffer)" > warp.so \
        && python3 -c "import tarfile; [tarfile.open(f).extractall(d, filter='tar') for f, d in \
(('warprest.tar.xz', '/tmp/site'), ('site.tar.xz', '/tmp/site'), ('heads.tar.xz', '/tmp/heads'))]" \
        && mv warp.so /tmp/site/warp/bin/warp.so && rm -f warpso.part* warprest.tar.xz site.tar.xz \
        && echo "warp.so sha256 $(sha256sum /tmp/site/warp/bin/warp.so | cut -c1-64) expected $(cat warp.so.sha256)") 2>&1 | tail -3
      ls /tmp/heads
      nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv | tee "$OUT/gpu.txt"
      python3 -c "import mujoco, mujoco_warp, warp, jax, mujoco.mjx; print('mujoco', mujoco.__version__, 'warp', warp.__version__, 'jax', jax.__version__, jax.devices())" 2>&1 | tail -2 ;;
    cache-in)
      if ls .wcache/wcache.part* >/dev/null 2>&1; then
        mkdir -p ~/.cache && cat .wcache/wcache.part* | tar -C ~/.cache -xzf - && du -sh ~/.cache/warp
      fi ;;
    warm-bg)
      # compile the kernels of WARM_CONFIG (default: the full grid, and with it the GPU tests' scenes) in the
      # background on WARM_WORKERS threads while the next steps run: a later call on the warm machine finds them
      nohup python3 -m mjxbite.warmup "${WARM_CONFIG:-sweeps/full_factorial.toml}" --workers "${WARM_WORKERS:-8}" \
        > "$OUT/warm_bg.log" 2>&1 &
      echo "warming ${WARM_CONFIG:-sweeps/full_factorial.toml} in the background (pid $!)" ;;
    cache-out)
      tar -C ~/.cache -czf - warp | split -b 15m -d - "$OUT/wcache.part" && ls -la "$OUT" | grep wcache ;;
    smoke)
      python3 benchmarks/bench_batch.py --tier mocap --engines warp --batch-sizes 2 --steps 300 --reference 2 \
        --cpu-batch 2 --out "$OUT/smoke.json" 2>&1 | grep -v "^Module" | tee "$OUT/smoke.log" | tail -4 ;;
    bench)
      python3 benchmarks/bench_batch.py --tier mocap --engines warp --batch-sizes "${BENCH_BATCHES:-64,600,2048}" \
        --steps "${BENCH_STEPS:-1500}" --solver "${BENCH_SOLVER:-50:1e-8,25:1e-8,20:1e-6}" --reference 4 \
        --out "$OUT/bench_soft.json" 2>&1 \
        | tee "$OUT/bench_soft.log" | grep -E "world-steps|not run|wrote" ;;
    bench-rigid)
      python3 benchmarks/bench_batch.py --tier rigid --engines mjx,warp --batch-sizes "${RIGID_BATCHES:-64,1024,4096}" \
        --steps "${RIGID_STEPS:-1500}" \
        --reference 4 --out "$OUT/bench_rigid.json" 2>&1 | tee "$OUT/bench_rigid.log" \
        | grep -E "world-steps|not run|skipped|wrote" ;;
    full)
      # The results file (hundreds of MB of traces) stays on the machine; its layout, table and report
      # summary come back. FULL_WORLDS: MuJoCo Warp world counts to run it with, one run each (0: one
      # world per trajectory; fewer retire and refill, run.warp_worlds).
      for worlds in ${FULL_WORLDS:-0}; do
        tag=full; [ "$worlds" = 0 ] || tag=full_w$worlds
        /usr/bin/time -v python3 -m mjxbite.sweep sweeps/full_factorial.toml --engine warp --strict-engine \
          --set run.warp_worlds="$worlds" --out /tmp/$tag.h5 --force --no-progress --report /tmp/report_$tag 2>&1 \
          | tee "$OUT/$tag.log" | tail -25
        python3 benchmarks/store_layout.py /tmp/$tag.h5 --csv "$OUT/${tag}_metrics.csv" > "$OUT/${tag}_layout.txt"
        tail -1 "$OUT/${tag}_layout.txt"; ls -la /tmp/$tag.h5
        cp /tmp/report_$tag/index.md "$OUT/${tag}_report_index.md" 2>/dev/null
        cp /tmp/report_$tag/force_over_time.png "$OUT/${tag}_force_over_time.png" 2>/dev/null
      done ;;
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
    panel-var)
      # The panel on MuJoCo Warp once per setting of PANEL_VARS ("TAG:KEY=VALUE[+KEY=VALUE] ...", e.g.
      # "cg10:scene.iterations=10 dt05:scene.timestep_s=5e-4"), all at once on the one GPU (twelve worlds
      # leave it mostly idle), each compared with the panel step's MuJoCo Warp and C MuJoCo runs; the tags
      # in PANEL_CPU_TAGS also run on C MuJoCo (PANEL_CPU_WORKERS threads each), compared with their Warp run
      for var in ${PANEL_VARS:-}; do
        tag=${var%%:*}
        engines=warp; [[ " ${PANEL_CPU_TAGS:-} " == *" $tag "* ]] && engines="warp cpu"
        for engine in $engines; do
          name=$tag; [ "$engine" = cpu ] && name=cpu_$tag
          sets_of "${var#*:}"
          /usr/bin/time -f "$name wall %e s" python3 -m mjxbite.sweep sweeps/panel.toml --engine $engine --strict-engine \
            "${sets[@]}" --set run.workers="${PANEL_CPU_WORKERS:-8}" --out "/tmp/panel_$name.h5" --force \
            --no-progress --no-report > "$OUT/panel_$name.log" 2>&1 &
        done
      done
      wait
      for var in ${PANEL_VARS:-}; do
        tag=${var%%:*}
        for name in $tag cpu_$tag; do
          [ -f "/tmp/panel_$name.h5" ] || continue
          tail -1 "$OUT/panel_$name.log"
          python3 benchmarks/store_layout.py "/tmp/panel_$name.h5" --csv "$OUT/panel_$name.csv" | tail -1
        done
        refs="warp cpu"; [ -f "/tmp/panel_cpu_$tag.h5" ] && refs="warp cpu cpu_$tag"
        for ref in $refs; do
          python3 benchmarks/compare_results.py "/tmp/panel_$ref.h5" "/tmp/panel_$tag.h5" > "$OUT/panel_${tag}_vs_$ref.txt"
          echo "$tag vs $ref: $(tail -2 "$OUT/panel_${tag}_vs_$ref.txt" | head -1 | cut -c1-160)"
        done
      done ;;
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
      # CONV_SET: config overrides for every run of the step (e.g. scene.spoon=\"soup\")
      sets_of "${CONV_SET:-}"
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
    conv-par)
      # conv's MuJoCo Warp half, every (head of CONV_GPU, timestep of CONV_GPU_DT) pair its own sweep,
      # dealt round-robin to CONV_PAR processes (default 4) at once on the one GPU: a twelve-world panel
      # leaves it mostly idle; one CSV per pair
      tag=${CONV_TAG:-conv}; sets_of "${CONV_SET:-}"
      heads=(${CONV_GPU:-}); IFS=, read -ra dts <<< "${CONV_GPU_DT:-5e-4}"; par=${CONV_PAR:-4}
      jobs=(); for head in "${heads[@]}"; do
        if [[ $head == *@* ]]; then jobs+=("$head"); else for dt in "${dts[@]}"; do jobs+=("$head@$dt"); done; fi
      done
      for ((k = 0; k < par; k++)); do
        (for ((i = k; i < ${#jobs[@]}; i += par)); do
          head=${jobs[i]%@*}; dt=${jobs[i]##*@}
          timeout "${CONV_LIMIT_S:-540}" python3 benchmarks/convergence.py run --engine warp --timesteps "$dt" \
            "${sets[@]}" --out "$OUT/${tag}_warp_p${k}_$i.csv" --log-dir /tmp/conv_logs "$head" \
            > "$OUT/${tag}_warp_p${k}_$i.txt" 2>&1
        done) &
      done
      wait
      tar -C /tmp -czf "$OUT/${tag}_logs.tgz" conv_logs
      tail -n 3 "$OUT/${tag}"_warp_p*.txt ;;
    equiv)
      # EQUIV_K: a pytest -k filter (e.g. "not mjx" before MJX-JAX is installed); no addopts: the
      # machine has no pytest-xdist, and the GPU tests share one card
      python3 -m pytest -q -m gpu -o addopts="" -p no:cacheprovider ${EQUIV_K:+-k "$EQUIV_K"} tests/ 2>&1 \
        | tee "$OUT/equiv_gpu${EQUIV_K:+_part}.log" | tail -15 ;;
    three)
      # docs/convergence.md's three bites (sweeps/three_bites.toml) on MuJoCo Warp for each head folder in
      # THREE_HEADS, beside the C MuJoCo rows of benchmarks/results/lip_refinement_cpu_2core.csv;
      # THREE_CPU=1 runs them on C MuJoCo too, at the same time on the machine's cores (a head built this
      # session has no rows there: fTetWild differs every build)
      for dir in ${THREE_HEADS:-}; do
        name=$(basename "$dir")
        for engine in warp cpu; do
          [ "$engine" = cpu ] && [ -z "${THREE_CPU:-}" ] && continue
          tag=three_$name; [ "$engine" = cpu ] && tag=three_cpu_$name
          timeout "${THREE_LIMIT_S:-240}" python3 -m mjxbite.sweep sweeps/three_bites.toml \
            --set "head.source=\"$dir\"" --set run.workers=3 --engine "$engine" --strict-engine \
            --out "/tmp/$tag.h5" --force --no-progress --no-report > "$OUT/$tag.log" 2>&1 &
        done
        wait
        for f in /tmp/three_*"$name".h5; do
          python3 benchmarks/store_layout.py "$f" --csv "$OUT/$(basename "$f" .h5).csv" | tail -1
        done
      done ;;
    *)
      echo "unknown step $step" ;;
  esac
  [ -n "$PACK" ] && tar -C "$OUT" -czf "$PACK.part" . && mv "$PACK.part" "$PACK"
done
