#!/usr/bin/env bash
# The GPU's timeline (bench/gpu-timeline: how much of a run the device sits idle between operations,
# and on what the host spends its CUDA calls) for the runs whose speed-up is limited by small
# subdomains, from the repository root on the GPU machine, with a packed build
# (tools/pack-device-binaries.sh packs the library and its CUPTI into lib/):
#   B=.device-bin bash gpu/run-device-timeline.sh
# Each run twice, without the library (its wall time) and with it (the timeline; CUPTI's records add
# to each launch's host cost, so the traced run is slower: both wall times are printed). About
# 2 minutes of device time. The JSON of each traced run lands in $OUT.
mkdir -p /tmp/deps; for f in .gpu-deps/*.deb; do dpkg -x "$f" /tmp/deps; done
export LD_LIBRARY_PATH=/tmp/deps/usr/lib/x86_64-linux-gnu
set -u
B=${B:-.device-bin}
OUT=${OUT:-/tmp/vrsph-device-timeline}
TMAX=${TMAX:-1}
mkdir -p "$OUT"
[ -d "$B" ] || { mkdir -p "$B" && tar -xJf "$B.tar.xz" -C "$B"; }
export LD_LIBRARY_PATH=$LD_LIBRARY_PATH:$(realpath "$B/lib")
lib=$(realpath "$B/lib/libvrsph-gpu-timeline.so")
nvidia-smi --query-gpu=name --format=csv,noheader
cyl=examples/cylinder2d
# name | case | extra options
runs=("vres3_lts_on|$cyl/cylinder2d_vres3_re100.xml|--lts on"
  "vres3_lts_off|$cyl/cylinder2d_vres3_re100.xml|--lts off"
  "uniform40|$cyl/cylinder2d_re100.xml|")
for r in "${runs[@]}"; do
  IFS='|' read -r name case extra <<<"$r"
  for traced in 0 1; do
    rm -rf "/tmp/tl_$name"
    if [ $traced = 1 ]; then
      CUDA_INJECTION64_PATH=$lib VRSPH_TIMELINE_OUT="$OUT/$name.json" timeout 120 "$B/vrsph" run "$case" \
        -o "/tmp/tl_$name" -q --gpu $extra --timemax "$TMAX" >/dev/null 2>"$OUT/$name.stderr"
    else
      timeout 120 "$B/vrsph" run "$case" -o "/tmp/tl_$name" -q --gpu $extra --timemax "$TMAX" >/dev/null 2>&1
    fi
    cp "/tmp/tl_$name/run.json" "$OUT/$name.traced$traced.run.json" 2>/dev/null
  done
  grep "vrsph-gpu-timeline" "$OUT/$name.stderr" | sed "s|^|$name: |"
done
echo "== table"
python3 - "$OUT" "${runs[@]}" <<'EOF'
import json, sys
out = sys.argv[1]
print("| run | global steps | solver wall untraced (s) | traced (s) | device span (s) | busy | idle share | kernels | mean kernel (us) | idle in gaps < 10 us / 10-100 us / > 100 us (s) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for r in sys.argv[2:]:
    name = r.split("|")[0]
    try:
        t = json.load(open(f"{out}/{name}.json"))
        w = [json.load(open(f"{out}/{name}.traced{k}.run.json")) for k in (0, 1)]
    except (OSError, ValueError) as e:
        print(f"| {name} | missing: {e} |")
        continue
    wall = [sum(v for k, v in j["wall_seconds"]["per_phase"].items() if k != "output") for j in w]
    g = t["idle_gaps"]
    small = sum(b["seconds"] for b in g if 0 <= b["to_us"] <= 10)
    mid = sum(b["seconds"] for b in g if b["from_us"] >= 10 and 0 < b["to_us"] <= 100)
    big = sum(b["seconds"] for b in g if b["to_us"] < 0)
    print(f"| {name} | {w[0]['steps']['global']} | {wall[0]:.3f} | {wall[1]:.3f} | {t['span_s']:.3f} | {t['busy_s']:.3f} | "
          f"{100 * t['idle_share']:.1f}% | {t['kernels']} | {t['mean_kernel_us']:.1f} | {small:.3f} / {mid:.3f} / {big:.3f} |")
EOF
