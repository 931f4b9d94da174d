#!/usr/bin/env bash
# The GPU measurements of local time stepping in one command (about 6 minutes of device time), from
# the repository root on the GPU machine, with packed builds (tools/pack-device-binaries.sh):
#   1. gpu/run-device-ab.sh: A against B (the VRes cost rows, the 3-level cylinder with LTS to t = 1,
#      B's VRes twin tests);
#   2. bench/lts-speedup.py on the 3-level cylinder to t = 4 for B, then each pack of EXTRA, then A
#      (LTS off and on, back to back), and for B again with --sync-timing (the achievable speed-up
#      needs each subdomain's own time; docs/results/lts.md);
#   3. B's test_gpu_backend; the uniform D/dx 40 cylinder to t = 4 (the headline's reference);
#   4. the mid-step repeat on a card: the dam break at c0 = 5 sqrt(g H), floor rule, CFL 0.2,
#      repeatmargin 1.05 (bench/lts-stability-sweep.py --gpu).
# Here first:  DEST=.device-bin-a tools/pack-device-binaries.sh SRC_A  (and -b for B), then carry
# .gpu-deps and the .device-bin-*.tar.xz named:
#   A=.device-bin-a B=.device-bin-b [EXTRA=".device-bin-x ..."] bash gpu/run-device-lts.sh
mkdir -p /tmp/deps; for f in .gpu-deps/*.deb; do dpkg -x "$f" /tmp/deps; done
export LD_LIBRARY_PATH=/tmp/deps/usr/lib/x86_64-linux-gnu
set -u
A=${A:-.device-bin-a} B=${B:-.device-bin-b} EXTRA=${EXTRA:-}
OUT=${OUT:-/tmp/vrsph-device-lts}
mkdir -p "$OUT"
for d in "$A" "$B" $EXTRA; do
  [ -d "$d" ] || { mkdir -p "$d" && tar -xJf "$d.tar.xz" -C "$d"; }
done
export LD_LIBRARY_PATH=$LD_LIBRARY_PATH:$(realpath "$A/lib")
nvidia-smi --query-gpu=name --format=csv,noheader
OUT=$OUT A=$A B=$B TMAX=1 timeout 240 bash gpu/run-device-ab.sh 2>&1 | tail -20
case=examples/cylinder2d/cylinder2d_vres3_re100.xml
for d in "$B" $EXTRA "$A"; do
  timeout 100 python3 bench/lts-speedup.py $case --vrsph "$d/vrsph" --gpu --timemax 4 \
    --json "/tmp/lts_$(basename "$d").json" 2>&1 | tail -2 | sed "s|^|$(basename "$d"): |"
done
timeout 100 python3 bench/lts-speedup.py $case --vrsph "$B/vrsph" --gpu --sync-timing --timemax 4 \
  --json "$OUT/lts_sync.json" 2>&1 | tail -8 | sed "s|^|$(basename "$B") --sync-timing: |"
timeout 120 "$B/tests/test_gpu_backend" >"$OUT/test_gpu_backend.log" 2>&1
echo "$(basename "$B"): test_gpu_backend rc=$? $(grep -c '^\[       OK' "$OUT/test_gpu_backend.log") ok"
grep -E "FAILED" "$OUT/test_gpu_backend.log" | head
rm -rf /tmp/uni
timeout 60 "$B/vrsph" run examples/cylinder2d/cylinder2d_re100.xml -o /tmp/uni -q --gpu --timemax 4 >/dev/null 2>&1
python3 -c "
import json; j = json.load(open('/tmp/uni/run.json')); w = j['wall_seconds']
print('uniform D/dx 40, t = 0 to 4: steps', j['steps']['global'], 'solver wall',
      round(sum(v for k, v in w['per_phase'].items() if k != 'output'), 3), 's')"
timeout 150 python3 bench/lts-stability-sweep.py --cfl 0.2 --rules floor --coefsound 5 --margin 1.05 --gpu \
  --vrsph "$B/vrsph" --json /tmp/sweep.json 2>&1 | tail -6
