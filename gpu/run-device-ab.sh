#!/usr/bin/env bash
# A/B of two packed builds on one card, from the repository root on the GPU machine: the
# variable-resolution cost rows (vrsph-bench-gpu --vres at SIZES, default 1e6,1e7) and the 3-level
# cylinder with LTS to TMAX (default 1; twice each, interleaved), then build B's VRes twin tests.
# Here first, for each build (a worktree or `git archive` of the revision for A):
#   DEST=.device-bin-a bash tools/pack-device-binaries.sh [SOURCE_DIR]    (and -b for the other)
# then carry .gpu-deps, .device-bin-a.tar.xz and .device-bin-b.tar.xz:
#   A=.device-bin-a B=.device-bin-b bash gpu/run-device-ab.sh
# About 100 s of device time. Results (the bench tables, the runs' run.json) under $OUT.
# BACKEND=1 also runs B's test_gpu_backend (the single-resolution twins, ~60 s); HEADLINE=1 also
# runs bench/lts-speedup.py on the cylinder to t = 4 with the uniform D/dx 40 run, for B then A
# (the headline ratio, ~50 s each).
mkdir -p /tmp/deps; for f in .gpu-deps/*.deb; do dpkg -x "$f" /tmp/deps; done
export LD_LIBRARY_PATH=/tmp/deps/usr/lib/x86_64-linux-gnu
set -u
A=${A:-.device-bin-a} B=${B:-.device-bin-b}
OUT=${OUT:-/tmp/vrsph-device-ab}
mkdir -p "$OUT"
for d in "$A" "$B"; do
  [ -d "$d" ] || { mkdir -p "$d" && tar -xJf "$d.tar.xz" -C "$d"; }
done
export LD_LIBRARY_PATH=$LD_LIBRARY_PATH:$(realpath "$A/lib")
nvidia-smi --query-gpu=name --format=csv,noheader
for d in "$A" "$B"; do
  n=$(basename "$d")
  timeout 70 "$d/bench/vrsph-bench-gpu" --vres --sizes "${SIZES:-1e6,1e7}" --target 0.8 --budget 60 >"$OUT/vres_$n.md" 2>&1
  echo "$n: vres bench rc=$?"
done
for d in "$A" "$B" "$A" "$B"; do
  n=$(basename "$d")
  rm -rf "/tmp/cyl_$n"
  "$d/vrsph" run examples/cylinder2d/cylinder2d_vres3_re100.xml -o "/tmp/cyl_$n" -q --gpu --lts on \
    --timemax "${TMAX:-1}" >/dev/null 2>&1
  cp "/tmp/cyl_$n/run.json" "$OUT/cyl_$n.run.json" 2>/dev/null
  python3 -c "
import json, sys
j = json.load(open(sys.argv[1])); w = j['wall_seconds']
print(sys.argv[2], 'cylinder 3 levels LTS on: steps', j['steps']['global'], 'wall', round(w['total'], 3), 's;',
      ', '.join(k + ' ' + str(round(v, 3)) for k, v in w['per_phase'].items()))" "$OUT/cyl_$n.run.json" "$n"
done
timeout 90 "$B/tests/test_gpu_vres" >"$OUT/test_gpu_vres.log" 2>&1
echo "$(basename "$B"): test_gpu_vres rc=$? $(grep -c '^\[       OK' "$OUT/test_gpu_vres.log") ok, $(grep "GPU - CPU" "$OUT/test_gpu_vres.log" | grep -vc '= pos 0.00e+00 dp, vel 0.00e+00 c0, rho 0.00e+00') not bit-identical"
for d in "$A" "$B"; do
  echo "== $(basename "$d")"
  grep "^| periodic" "$OUT/vres_$(basename "$d").md"
done
if [ "${BACKEND:-0}" = 1 ]; then
  timeout 150 "$B/tests/test_gpu_backend" >"$OUT/test_gpu_backend.log" 2>&1
  echo "$(basename "$B"): test_gpu_backend rc=$? $(grep -E '^\[  (PASSED|FAILED)' "$OUT/test_gpu_backend.log" | tr '\n' ' ')"
fi
if [ "${HEADLINE:-0}" = 1 ]; then
  for d in "$B" "$A"; do
    echo "== headline $(basename "$d")"
    timeout 130 python3 bench/lts-speedup.py examples/cylinder2d/cylinder2d_vres3_re100.xml --vrsph "$d/vrsph" --gpu \
      --timemax 4 --uniform examples/cylinder2d/cylinder2d_re100.xml --json "$OUT/headline_$(basename "$d").json" 2>&1 | tail -6
  done
fi
