#!/usr/bin/env bash
# The 12-bite panel (sweeps/panel.toml) on MuJoCo Warp for several head folders at once, one process a
# head (a 12-world batch leaves the GPU mostly idle, so they run side by side), then one CSV of every
# head's metrics (column `head`) and one log, under $OUT:
#
#   bash benchmarks/panel_heads.sh HEAD_DIR [HEAD_DIR ...]   # sweep options via $PANEL_SET, limit $PANEL_TIMEOUT_S
#
# docs/convergence.md is built from these tables (mesh resolution and build-to-build spread). A head
# of another size needs MuJoCo Warp kernels of its own: compile them first (../shared/tools/
# warp_aot_compile.py on each head's scene) or give a fresh machine one head at a time; seven heads
# compiling side by side on a fresh H100 did not finish in 380 s (2026-12-16).
set -u
OUT=${OUT:-/tmp/out}
mkdir -p "$OUT"
for head in "$@"; do
  name=$(basename "$head")
  timeout "${PANEL_TIMEOUT_S:-3600}" python3 -m mjxbite.sweep sweeps/panel.toml --engine warp --strict-engine \
    --set "head.source=\"$(realpath "$head")\"" ${PANEL_SET:-} --out "/tmp/panel_$name.h5" --force \
    --no-progress --no-report > "/tmp/panel_$name.log" 2>&1 &
done
wait
python3 - "$OUT/panel_heads.csv" "$@" <<'PY'
import sys
from pathlib import Path

import pandas as pd

from mjxbite import store

frames = []
for head in sys.argv[2:]:
    name = Path(head).name
    try:
        frame = store.load(f"/tmp/panel_{name}.h5")
    except store.StoreError as exc:
        print(f"{name}: {exc}")
        continue
    frames.append(frame.assign(head=name))
pd.concat(frames).to_csv(sys.argv[1])
print(pd.concat(frames).groupby("head")[["soft_impulse_n_s", "soft_robust_peak_force_n", "total_force_n"]].sum())
PY
for head in "$@"; do
  name=$(basename "$head")
  echo "== $name"
  grep -E "kernel modules|ran |unstable|error" "/tmp/panel_$name.log" || tail -3 "/tmp/panel_$name.log"
done | tee "$OUT/panel_heads.log"
