#!/usr/bin/env bash
# Both precisions on one card (docs/results/precision.md), from the repository root on the GPU
# machine with .gpu-deps carried: builds the double and the mixed programs side by side (about 3
# minutes on 16 cores), runs the GPU-vs-CPU twin tests of each (the mixed build's twins still carry
# the double tolerance: their printed divergences are the measurement), then vrsph-bench-gpu for
# the 3D periodic box and Taylor-Green 2D at SIZES (default 1e6,1e7) in double, then mixed, on the
# same card. Results under $OUT; the bench tables last.
mkdir -p /tmp/deps; for f in .gpu-deps/*.deb; do dpkg -x "$f" /tmp/deps; done
export CMAKE_PREFIX_PATH=/tmp/deps/usr LD_LIBRARY_PATH=/tmp/deps/usr/lib/x86_64-linux-gnu
set -uo pipefail
OUT=${OUT:-/tmp/vrsph-device-precision}
mkdir -p "$OUT"
T0=$(date +%s)
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
ca=(-DCMAKE_BUILD_TYPE=Release -DVRSPH_WITH_CUDA=ON -DVRSPH_WITH_VTK=OFF -DVRSPH_BUILD_BENCH=ON -DCMAKE_CUDA_ARCHITECTURES=90)
command -v nvcc >/dev/null 2>&1 || ca+=(-DCMAKE_CUDA_COMPILER=/usr/local/cuda/bin/nvcc)
build() {  # $1 precision
  cmake -S . -B "build-$1" "${ca[@]}" -DVRSPH_PRECISION="$1" >"$OUT/configure_$1.log" 2>&1 &&
    cmake --build "build-$1" -j8 --target vrsph-bench-gpu test_gpu_backend test_gpu_vres >"$OUT/build_$1.log" 2>&1 &&
    rm -f "$OUT/configure_$1.log" "$OUT/build_$1.log"
}
build double &
build mixed &
wait
echo "built at $(($(date +%s) - T0)) s"
for pr in double mixed; do
  [ -x "build-$pr/bench/vrsph-bench-gpu" ] || { echo "$pr: build failed"; grep -E "error" -A3 "$OUT/build_$pr.log" | head -20; continue; }
  for t in test_gpu_backend test_gpu_vres; do
    timeout "${TEST_S:-150}" "build-$pr/tests/$t" >"$OUT/${t}_$pr.log" 2>&1
    echo "$t $pr rc=$? $(grep -cE '^\[       OK' "$OUT/${t}_$pr.log") ok, $(grep -cE '^\[  FAILED  \] [A-Z]' "$OUT/${t}_$pr.log") failed at $(($(date +%s) - T0)) s"
    grep -E "GPU - CPU" "$OUT/${t}_$pr.log" | head -8
  done
done
for pr in double mixed; do
  [ -x "build-$pr/bench/vrsph-bench-gpu" ] || continue
  timeout "${BENCH_S:-200}" "build-$pr/bench/vrsph-bench-gpu" --cases periodicbox3d,taylorgreen2d --sizes "${SIZES:-1e6,1e7}" \
    --target 0.8 --json "$OUT/bench_$pr.json" >"$OUT/bench_$pr.md" 2>"$OUT/bench_$pr.err"
  echo "bench $pr rc=$? at $(($(date +%s) - T0)) s"
done
for pr in double mixed; do
  echo "=== $pr"
  cat "$OUT/bench_$pr.md" 2>/dev/null | tail -12
done
