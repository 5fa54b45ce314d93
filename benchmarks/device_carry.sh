#!/usr/bin/env bash
# Build the carry of a device session (benchmarks/device_session.sh) on this machine, from the package
# registry, into .wcall1/ (call 1), .wcall2/ and .wcache/ (call 2); all git-ignored. A fresh checkout
# has none of them, and each call may carry 64 MiB with the tree:
#
#   bash benchmarks/device_carry.sh [HEAD_DIR ...]     # ~20-40 min on 2 cores, most of it the kernels
#
# - warp-lang's warp.so (299 MB) is xz-compressed (78 MB) and cut at 36 MB: part00 travels with the
#   rest of warp (its tests and examples left out) in call 1, part01 (42 MB) in call 2, so that each
#   call leaves ~3 MB for the tree to grow (~7 MB with the shipped heads);
# - mujoco, mujoco-core, mujoco-mjx (a folder inside mujoco/), mujoco-warp and trimesh for Python 3.12,
#   unpacked from their wheels without their tests, test data and docs: site.tar.xz, 6 MB;
# - the head folders named (head.xml and head.json only) as heads.tar.xz, unpacked into /tmp/heads;
# - the MuJoCo Warp kernels, compiled here for sm_90 (H100/H200) by mjxbite warmup: the full grid (and
#   with it the GPU tests, whose scenes launch the same modules), both tiers of bench_batch.py, and
#   sweeps/three_bites.toml on each head folder (a head of another size adds 3 modules); with CONV_SET
#   ("KEY=VALUE[+KEY=VALUE]", as device_session.sh conv takes it) also sweeps/convergence.toml with those
#   overrides on the shipped reference head and on each head folder. CARRY_WARM=0 leaves the kernels out
#   (they then compile on the device machine, ~4 min of its time).
set -euo pipefail
cd "$(dirname "$0")/.."
WORK=${WORK:-/tmp/device_carry}
rm -rf "$WORK" .wcall1 .wcall2 .wcache && mkdir -p "$WORK/site" "$WORK/warp" .wcall1 .wcall2 .wcache
P=(--only-binary=:all: --python-version 3.12 --implementation cp --platform manylinux_2_28_x86_64
  --platform manylinux_2_27_x86_64 --platform manylinux_2_17_x86_64 --platform manylinux2014_x86_64 --platform any)
python -m pip download -q --no-deps "${P[@]}" -d "$WORK/whl" mujoco==4.0.1 mujoco-core==4.0.1 \
  mujoco-mjx==3.17.0 mujoco-warp==4.0.0 warp-lang==1.19.0 trimesh
unzip_to() { python -c "import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])" "$1" "$2"; }
unzip_to "$WORK"/whl/warp_lang-*.whl "$WORK/warp"
for wheel in "$WORK"/whl/{mujoco-,mujoco_core,mujoco_mjx,mujoco_warp,trimesh}*.whl; do unzip_to "$wheel" "$WORK/site"; done
so="$WORK/warp/warp/bin/warp.so"
sha256sum "$so" | cut -c1-64 > .wcall1/warp.so.sha256
xz -9e -T2 -c "$so" > "$WORK/warpso.xz"
head -c 36000000 "$WORK/warpso.xz" > .wcall1/warpso.part00 && tail -c +36000001 "$WORK/warpso.xz" > .wcall2/warpso.part01
tar -C "$WORK/warp" --exclude=warp/bin/warp.so --exclude=warp/tests --exclude=warp/examples -cf - warp \
  warp_lang-1.19.0.dist-info | xz -9 -T2 > .wcall1/warprest.tar.xz
(cd "$WORK/site" && tar --exclude=mujoco/mjx/test_data --exclude=mujoco_warp/test_data --exclude=mujoco/doc \
  --exclude='*_test.py' -cf - ./*) | xz -9 -T2 > .wcall2/site.tar.xz
mkdir -p "$WORK/heads"
for dir in "$@"; do mkdir -p "$WORK/heads/$(basename "$dir")" && cp "$dir"/head.{xml,json} "$WORK/heads/$(basename "$dir")/"; done
tar -C "$WORK/heads" -cf - . | xz -9 -T2 > .wcall2/heads.tar.xz
export WARP_CACHE_PATH="$WORK/wc/warp"
# a warmup that fails here (a head too big for this machine's memory: MuJoCo Warp's put_model needs ~16
# nv^2 bytes) says so and the build goes on; those kernels then compile on the device machine
warm() { python -m mjxbite.warmup "$@" --arch sm_90 | tail -1 || echo "not compiled here: $*"; }
if [ "${CARRY_WARM:-1}" != 0 ]; then
  warm sweeps/full_factorial.toml
  for tier in mocap rigid; do
    warm sweeps/default.toml --set scene.tier="\"$tier\"" --set scene.iterations=50
  done
  for dir in "$@"; do warm sweeps/three_bites.toml --set head.source="\"$(realpath "$dir")\""; done
fi
if [ -n "${CONV_SET:-}" ]; then
  source benchmarks/sets_of.sh && sets_of "$CONV_SET"
  for dir in assets/heads/reference "$@"; do
    warm sweeps/convergence.toml "${sets[@]}" --set head.source="\"$(realpath "$dir")\""
  done
fi
[ -d "$WORK/wc" ] && tar -C "$WORK/wc" -czf - warp | split -b 30m -d - .wcache/wcache.part
du -cb .wcall1/* | tail -1 | sed 's/total/bytes in call 1 (.wcall1)/'
du -cb .wcall2/* .wcache/* | tail -1 | sed 's/total/bytes in call 2 (.wcall2, .wcache)/'
