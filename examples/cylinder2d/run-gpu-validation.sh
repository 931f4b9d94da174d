#!/usr/bin/env bash
# The cylinder at Re = 100 on the GPU machine, from the repository root, one stage per command:
#   run-gpu-validation.sh tests        build, the GPU-vs-CPU tests
#   run-gpu-validation.sh CASE.xml FROM  build, run that case on the GPU, statistics from t = FROM
#   run-gpu-validation.sh DDX [TMAX [FROM]]  build, run D/dx = DDX to TMAX (default 80) on the GPU,
#                                       statistics from FROM (default TMAX / 2); LATERAL=L sets the
#                                       lateral period in D (default 20), UPSTREAM=U the inlet's
#                                       distance (default 16) and OUTLET=farfield|pressure the outlet.
# Each run stops itself before WALL seconds (default 500) with a checkpoint (vrsph run
# --wall-limit), so that a later command can continue it: the run folder is RUNROOT/NAME (default
# RUNROOT=$OUT), and a run whose folder already holds a checkpoint continues from it. Keep RUNROOT
# in an ignored folder of the repository (e.g. out/device) and the folder survives between the
# commands of one warm machine, as long as those commands do not carry that folder (a carried
# folder replaces the machine's copy); RESTART=DIR continues from a copy of an earlier run's folder.
# Across machines: CKPT_BACK=1 sends the stopped run's checkpoint back as $OUT/NAME/ckpt.vrc.xz.NN
# (ckpt.tgz.NN, gzip, where xz is missing; pieces of 15 MiB); put those pieces in an ignored folder
# here, carry it, and set
# RESTART_PARTS=that/folder. Results (statistics, run.json and the forces decimated to every 10th
# step, gzipped, from the restart time on when the run folder is new) under $OUT/NAME; join the
# pieces of several commands with merge_forces.py. A short table last.
set -uo pipefail
OUT=${OUT:-/tmp/cyl-gpu}
BUILD=${BUILD:-build-device}
WALL=${WALL:-500}
[ -d "$BUILD/lib" ] && export LD_LIBRARY_PATH="${LD_LIBRARY_PATH:+$LD_LIBRARY_PATH:}$(realpath "$BUILD/lib")"  # tools/pack-device-binaries.sh
mkdir -p "$OUT"
BACKEND=${BACKEND---gpu}  # BACKEND= (empty) with SKIP_BUILD=1 BUILD=build: the same steps on the CPU, to try the script
# The log of a good build is removed: at most 8 files come back from the machine.
build() {
  [ "${SKIP_BUILD:-0}" = 1 ] && return 0
  cmake --build "$BUILD" -j16 "$@" >"$OUT/build.log" 2>&1 || { grep -E "error" -A3 "$OUT/build.log" | head -40; return 1; }
  rm -f "$OUT/build.log" "$OUT/configure.log"
}
cuda_args=()
command -v nvcc >/dev/null 2>&1 || cuda_args+=(-DCMAKE_CUDA_COMPILER=/usr/local/cuda/bin/nvcc)
[ "${SKIP_BUILD:-0}" = 1 ] || cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DVRSPH_WITH_CUDA=ON -DVRSPH_WITH_VTK=OFF \
  -DVRSPH_BUILD_BENCH=OFF -DCMAKE_CUDA_ARCHITECTURES=90 "${cuda_args[@]}" >"$OUT/configure.log" 2>&1 ||
  { tail -20 "$OUT/configure.log"; exit 1; }
stage=${1:-tests}
if [ "$stage" = tests ]; then
  build --target test_gpu_backend || exit 1
  "$BUILD/tests/test_gpu_backend" >"$OUT/test_gpu_backend.log" 2>&1
  echo "== GPU-vs-CPU tests (rc=$?):"
  grep -E "FAILED|PASSED|SKIPPED" "$OUT/test_gpu_backend.log" | head -20
  exit 0
fi
build --target vrsph vrsph-post || exit 1
if [[ "$stage" == *.xml ]]; then
  case_xml=$stage
  name=$(basename "$stage" .xml)
  from=${2:-30}
else
  ddx=$stage
  tmax=${2:-80}
  lateral=${LATERAL:-20}
  upstream=${UPSTREAM:-16}
  outlet=${OUTLET:-pressure}
  name="cyl${ddx}_w${lateral}_u${upstream}_${outlet}"
  mkdir -p "${RUNROOT:-$OUT}"
  case_xml="${RUNROOT:-$OUT}/$name.xml"
  python3 examples/cylinder2d/make_case.py --ddx "$ddx" --tmax "$tmax" --timeout "$tmax" --lateral "$lateral" \
    --upstream "$upstream" --outlet "$outlet" --flow-probes --probe-interval "${PROBE_INTERVAL:-1}" >"$case_xml"  # sparse wake samples: each copies all particles to the host
  from=${3:-$(python3 -c "print($tmax / 2)")}
fi
run="${RUNROOT:-$OUT}/$name"
restart=()
if [ -n "${RESTART:-}" ] && [ -f "$RESTART/checkpoint.vrc" ]; then
  mkdir -p "$run" && cp -r "$RESTART"/. "$run"/
fi
unpacked=0
if [ -n "${RESTART_PARTS:-}" ] && [ ! -f "$run/checkpoint.vrc" ]; then
  unpacked=1
  mkdir -p "$run"
  if compgen -G "$RESTART_PARTS/ckpt.vrc.xz.*" >/dev/null; then
    cat "$RESTART_PARTS"/ckpt.vrc.xz.* | xz -dc >"$run/checkpoint.vrc.part" && mv "$run/checkpoint.vrc.part" "$run/checkpoint.vrc"
  else
    cat "$RESTART_PARTS"/ckpt.tgz.* | tar -xzf - -C "$run"
  fi || { echo "bad RESTART_PARTS"; rm -f "$run/checkpoint.vrc.part"; exit 1; }
fi
[ -f "$run/checkpoint.vrc" ] && restart=(--restart "$run")
# --wall-limit stops it with a checkpoint (exit 5); the timeout is only a backstop (SIGINT: also a checkpoint).
timeout -s INT $((WALL + 60)) "$BUILD/vrsph" run "$case_xml" $BACKEND --out "$run" -q --checkpoint-every 120 \
  --wall-limit "$WALL" "${restart[@]}"
rc=$?
rm -rf "$run/particles"  # frames of a million particles do not travel back
# One PSD segment over the whole window (a few samples fewer than the rows: the uniform resampling).
nseg=$(awk -F, -v t0="$from" 'NR > 1 && $1 >= t0 { n++ } END { print int(n * 0.99) }' "$run/forces.csv")
"$BUILD/postprocessing/vrsph-post" forces "$run/forces.csv" --from "$from" --length 1 --velocity 1 --nseg "$nseg" \
  --json "$run/forces_stats.json" --psd "$run/cl_psd.csv" >"$run/forces_stats.txt" 2>&1
res="$OUT/$name"
mkdir -p "$res"
cp "$run/forces_stats.json" "$run/forces_stats.txt" "$run/run.json" "$res/" 2>/dev/null
# Every 10th global step (row k of forces.csv is step s0 + k: s0 > 0 when this folder began at a carried checkpoint).
s0=0
[ "$unpacked" = 1 ] && s0=$(sed -n 's/.*"restarted_from_step": *\([0-9]*\).*/\1/p' "$run/run.json")
awk -v s0="${s0:-0}" 'NR == 1 || (NR - 1 + s0) % 10 == 1' "$run/forces.csv" | gzip >"$res/forces_every10.csv.gz"
if [ "${CKPT_BACK:-0}" = 1 ] && [ "$rc" != 0 ] && [ -f "$run/checkpoint.vrc" ]; then
  # xz leaves about 57% of a developed run's checkpoint, gzip -1 63%: at D/dx = 40 that is 3 pieces, not 4.
  if command -v xz >/dev/null 2>&1; then
    xz -1 -T0 -c "$run/checkpoint.vrc" | split -b 15M -d - "$res/ckpt.vrc.xz."
  else
    tar -cf - -C "$run" checkpoint.vrc | gzip -1 | split -b 15M -d - "$res/ckpt.tgz."
  fi
  ls -la "$res"/ckpt.*
fi
echo "== $stage: run rc=$rc (5: stopped at WALL with a checkpoint, continue it), stats from t = $from:"
grep -E '"(time|fluid|wall_seconds|status)"' "$run/run.json" | head -6
tail -3 "$run/diagnostics.csv" | cut -d, -f1,4,6,7,8
cat "$run/forces_stats.txt"
