#!/usr/bin/env bash
# Validation 6a of docs/results/vres.md on the GPU machine, from the repository root: the 3-level
# VRes cylinder (examples/cylinder2d/cylinder2d_vres3_re100.xml) and the uniform D/dx 40 run of
# the same domain, side by side on one card (the small VRes run is bound by kernel launches, which
# overlap the uniform run's kernels), to TMAX (default 140) so that the window [FROM, TMAX]
# (FROM default 80) holds 10 shedding periods once the wake is developed (about t = 74).
# Each command stops both runs before WALL seconds (default 500) with checkpoints under RUNROOT
# (default out/device, kept by a warm machine); the same command again continues them.
# Carry .gpu-deps and .device-bin.tar.xz (tools/pack-device-binaries.sh) as for gpu/run-device-vres.sh.
# Results: $OUT/vres/<case>/ and $OUT/uniform/<case>/ (statistics, run.json, every 10th force row).
mkdir -p /tmp/deps; for f in .gpu-deps/*.deb; do dpkg -x "$f" /tmp/deps; done
export CMAKE_PREFIX_PATH=/tmp/deps/usr LD_LIBRARY_PATH=/tmp/deps/usr/lib/x86_64-linux-gnu
B=.device-bin
[ -d $B ] || { mkdir -p $B && tar -xJf $B.tar.xz -C $B; }
nvidia-smi --query-gpu=name --format=csv,noheader
TMAX=${TMAX:-140} FROM=${FROM:-80}
export RUNROOT=${RUNROOT:-out/device} WALL=${WALL:-500} BUILD=$B SKIP_BUILD=1
mkdir -p "$RUNROOT" "$OUT/vres" "$OUT/uniform"
xml=$RUNROOT/cylinder2d_vres3_re100.xml
sed "s/key=\"TimeMax\" value=\"[0-9.]*\"/key=\"TimeMax\" value=\"$TMAX\"/" \
  examples/cylinder2d/cylinder2d_vres3_re100.xml >"$xml"
OUT=$OUT/vres bash examples/cylinder2d/run-gpu-validation.sh "$xml" "$FROM" >"$RUNROOT/vres.log" 2>&1 &
OUT=$OUT/uniform bash examples/cylinder2d/run-gpu-validation.sh 40 "$TMAX" "$FROM" >"$RUNROOT/uniform.log" 2>&1 &
wait
for r in vres uniform; do
  echo "=== $r"
  cat "$RUNROOT/$r.log"
done
