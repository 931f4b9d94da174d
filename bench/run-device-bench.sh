#!/usr/bin/env bash
# The short GPU check of a change to the interaction or the step (run from the repository root on
# the GPU machine, .gpu-deps carried): builds test_gpu_backend and vrsph-bench-gpu (CUDA, sm_90,
# no VTK), runs the GPU-vs-CPU tests, then the 1e7 benchmark of the two target cases. With
# BASE=dir (a `git archive` of the commit to compare with, carried as an ignored folder) it builds
# that commit's bench alongside and runs it right after, on the same card: the A/B. About 4 minutes
# (6 with BASE). BUILD=dir SKIP_BUILD=1 uses programs built beforehand (tools/pack-device-binaries.sh).
# Results under $OUT; the tables last.
mkdir -p /tmp/deps; for f in .gpu-deps/*.deb; do dpkg -x "$f" /tmp/deps; done
export CMAKE_PREFIX_PATH=/tmp/deps/usr LD_LIBRARY_PATH=/tmp/deps/usr/lib/x86_64-linux-gnu
set -uo pipefail
OUT=${OUT:-/tmp/vrsph-device-bench}
mkdir -p "$OUT"
T0=$(date +%s)
B=${BUILD:-build-device}
[ -d "$B/lib" ] && export LD_LIBRARY_PATH="$LD_LIBRARY_PATH:$(realpath "$B/lib")"  # a packed CUDA runtime
ca=(-DCMAKE_BUILD_TYPE=Release -DVRSPH_WITH_CUDA=ON -DVRSPH_WITH_VTK=OFF -DVRSPH_BUILD_BENCH=ON -DCMAKE_CUDA_ARCHITECTURES=90)
command -v nvcc >/dev/null 2>&1 || ca+=(-DCMAKE_CUDA_COMPILER=/usr/local/cuda/bin/nvcc)
bench() {  # $1 build dir, $2 tag
  timeout "${BENCH_S:-150}" "$1/bench/vrsph-bench-gpu" --cases taylorgreen2d,periodicbox3d --sizes 1e7 --target 0.8 \
    --json "$OUT/gpu_bench_$2.json" >"$OUT/gpu_bench_$2.md" 2>"$OUT/bench_$2.err"
  echo "bench $2 rc=$? at $(($(date +%s) - T0)) s"
}
if [ -n "${BASE:-}" ]; then
  (cmake -S "$BASE" -B build-base "${ca[@]}" -DVRSPH_BUILD_TESTS=OFF >"$OUT/configure_base.log" 2>&1 &&
    cmake --build build-base -j8 --target vrsph-bench-gpu >"$OUT/build_base.log" 2>&1) &
fi
if [ "${SKIP_BUILD:-0}" != 1 ]; then
  cmake -S . -B "$B" "${ca[@]}" >"$OUT/configure.log" 2>&1 || { tail -20 "$OUT/configure.log"; exit 1; }
  cmake --build "$B" -j16 --target test_gpu_backend vrsph-bench-gpu >"$OUT/build.log" 2>&1 ||
    { grep -E "error" -A3 "$OUT/build.log" | head -40; exit 1; }
fi
wait
rm -f "$OUT/configure.log" "$OUT/build.log"  # at most 8 files come back from the machine
[ -x build-base/bench/vrsph-bench-gpu ] && rm -f "$OUT/configure_base.log" "$OUT/build_base.log"
echo "built at $(($(date +%s) - T0)) s"
timeout "${TEST_S:-120}" "$B/tests/test_gpu_backend" >"$OUT/test_gpu_backend.log" 2>&1
trc=$?
echo "test_gpu_backend rc=$trc at $(($(date +%s) - T0)) s"
grep -E "FAILED|PASSED|SKIPPED" "$OUT/test_gpu_backend.log" | head -12
bench "$B" new
if [ -n "${BASE:-}" ]; then
  if [ -x build-base/bench/vrsph-bench-gpu ]; then bench build-base base; else echo "base build failed"; tail -5 "$OUT/build_base.log"; fi
fi
find "$OUT" -name '*.err' -empty -delete
nvidia-smi --query-gpu=name --format=csv,noheader 2>/dev/null
for f in "$OUT"/gpu_bench_*.md; do [ -f "$f" ] && { echo "== $(basename "$f")"; tail -12 "$f"; }; done
exit $trc
