#!/usr/bin/env bash
# The mid-step refill (VResMidStepRefill, docs/design.md "Refill at every half step") on a card, in
# one command (about 4 minutes), from the repository root on the GPU machine with a packed build
# (here first: DEST=.device-bin-m TESTS="test_physics_vres_poiseuille" tools/pack-device-binaries.sh,
# then carry .gpu-deps and .device-bin-m.tar.xz):
#   1. test_gpu_vres: GPU = CPU with the refill (UniformFlowLtsMidStepRefill) and without;
#   2. the Poiseuille box with the refill, uniform stepping against LTS, on the GPU backend;
#   3. its cost: the 3-level cylinder to t = 4 with LTS off and on, the refill off and on, twice,
#      interleaved; solver wall and VR phase from run.json.
#   B=.device-bin-m bash gpu/run-device-midstep.sh
mkdir -p /tmp/deps; for f in .gpu-deps/*.deb; do dpkg -x "$f" /tmp/deps; done
export LD_LIBRARY_PATH=/tmp/deps/usr/lib/x86_64-linux-gnu
set -u
B=${B:-.device-bin-m}
OUT=${OUT:-/tmp/vrsph-device-midstep}
mkdir -p "$OUT"
[ -d "$B" ] || { mkdir -p "$B" && tar -xJf "$B.tar.xz" -C "$B"; }
export LD_LIBRARY_PATH=$LD_LIBRARY_PATH:$(realpath "$B/lib")
card=$(nvidia-smi --query-gpu=name --format=csv,noheader | head -1)
echo "card: $card, build $(cat "$B/SOURCE")"
timeout 200 "$B/tests/test_gpu_vres" >"$OUT/test_gpu_vres.log" 2>&1
echo "test_gpu_vres rc=$? $(grep -c '^\[       OK' "$OUT/test_gpu_vres.log") ok, $(grep -c '^\[  FAILED' "$OUT/test_gpu_vres.log") failed"
grep -E "^\[  FAILED|Failure" "$OUT/test_gpu_vres.log" | head -5
VRSPH_TEST_BACKEND=gpu timeout 150 "$B/tests/test_physics_vres_poiseuille" --gtest_filter='*MidStep*' \
  >"$OUT/poiseuille_gpu.log" 2>&1
echo "poiseuille (GPU) rc=$?: $(grep 'mid-step refill:' "$OUT/poiseuille_gpu.log")"
case=examples/cylinder2d/cylinder2d_vres3_re100.xml
rows=()
for rep in 1 2; do
  for lts in off on; do
    for refill in off on; do
      d=/tmp/cyl_${lts}_${refill}_$rep
      rm -rf "$d"
      timeout 120 "$B/vrsph" run $case -o "$d" -q --gpu --timemax 4 --lts $lts --vres-midstep-refill $refill \
        >/dev/null 2>"$d.err" || echo "run lts $lts refill $refill failed: $(tail -2 "$d.err")"
      rows+=("$lts $refill $rep $d")
    done
  done
done
printf '%s\n' "${rows[@]}" | python3 -c "
import json, sys
print('| LTS | mid-step refill | run | global steps | solver wall (s) | VR (s) |')
print('|---|---|---|---|---|---|')
for line in sys.stdin:
    lts, refill, rep, d = line.split()
    try:
        j = json.load(open(d + '/run.json'))
    except Exception as e:
        print('|', lts, '|', refill, '|', rep, '| failed |', e, '| |'); continue
    w = j['wall_seconds']['per_phase']
    solver = sum(v for k, v in w.items() if k != 'output')
    print('|', lts, '|', refill, '|', rep, '|', j['steps']['global'], '|', round(solver, 3), '|', round(w['VR'], 3), '|')
" | tee "$OUT/cylinder_cost.md"
