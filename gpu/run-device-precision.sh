#!/usr/bin/env bash
# Both precisions on one card (docs/results/precision.md), from the repository root on the GPU
# machine with .gpu-deps carried. The programs come either packed here (no device time spent on a
# build):
#   bash tools/pack-device-binaries.sh                      (double, into .device-bin)
#   PRECISION=mixed bash tools/pack-device-binaries.sh      (mixed, into .device-bin-mixed)
# then carry .gpu-deps, .device-bin.tar.xz and .device-bin-mixed.tar.xz and set PACKED=1;
# or are built there (the default: double and mixed side by side, about 3 minutes on 16 cores).
# STAGE=tests: the GPU-vs-CPU twin tests of each precision (the mixed build's twins carry the
# tolerances justified in tests/test_gpu_backend.cpp; their printed divergences are the
# measurement); STAGE=bench: vrsph-bench-gpu for the 3D periodic box and Taylor-Green 2D at SIZES
# (default 1e6,1e7), double then mixed, on the same card; STAGE=all (default): both.
# Results under $OUT; the bench tables last.
mkdir -p /tmp/deps; for f in .gpu-deps/*.deb; do dpkg -x "$f" /tmp/deps; done
export CMAKE_PREFIX_PATH=/tmp/deps/usr LD_LIBRARY_PATH=/tmp/deps/usr/lib/x86_64-linux-gnu
set -uo pipefail
OUT=${OUT:-/tmp/vrsph-device-precision}
STAGE=${STAGE:-all}
mkdir -p "$OUT"
T0=$(date +%s)
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
declare -A dir
if [ "${PACKED:-0}" = 1 ]; then
  for d in .device-bin .device-bin-mixed; do
    [ -d $d ] || { mkdir -p $d && tar -xJf $d.tar.xz -C $d; }
  done
  dir[double]=.device-bin
  dir[mixed]=.device-bin-mixed
  export LD_LIBRARY_PATH=$LD_LIBRARY_PATH:$(realpath .device-bin/lib)
else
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
  dir[double]=build-double
  dir[mixed]=build-mixed
  echo "built at $(($(date +%s) - T0)) s"
fi
for pr in double mixed; do
  [ -x "${dir[$pr]}/bench/vrsph-bench-gpu" ] || { echo "$pr: no programs"; grep -E "error" -A3 "$OUT/build_$pr.log" 2>/dev/null | head -20; }
done
if [ "$STAGE" = all ] || [ "$STAGE" = tests ]; then
  for pr in ${PRECISIONS:-mixed double}; do
    for t in ${TWINS:-test_gpu_backend test_gpu_vres}; do
      [ -x "${dir[$pr]}/tests/$t" ] || continue
      timeout "${TEST_S:-150}" "${dir[$pr]}/tests/$t" >"$OUT/${t}_$pr.log" 2>&1
      echo "$t $pr rc=$? $(grep -cE '^\[       OK' "$OUT/${t}_$pr.log") ok, $(grep -cE '^\[  FAILED  \] [A-Z]' "$OUT/${t}_$pr.log") failed at $(($(date +%s) - T0)) s"
      grep -E "GPU - CPU|Failure" -A2 "$OUT/${t}_$pr.log" | head -16
    done
  done
fi
if [ "$STAGE" = all ] || [ "$STAGE" = bench ]; then
  for pr in double mixed; do
    [ -x "${dir[$pr]}/bench/vrsph-bench-gpu" ] || continue
    timeout "${BENCH_S:-200}" "${dir[$pr]}/bench/vrsph-bench-gpu" --cases ${CASES:-periodicbox3d,taylorgreen2d} --sizes "${SIZES:-1e6,1e7}" \
      --target 0.8 --budget "${BENCH_BUDGET:-270}" --json "$OUT/bench_$pr.json" >"$OUT/bench_$pr.md" 2>"$OUT/bench_$pr.err"
    echo "bench $pr rc=$? at $(($(date +%s) - T0)) s"
  done
  for pr in double mixed; do
    echo "=== $pr"
    tail -12 "$OUT/bench_$pr.md" 2>/dev/null
  done
fi
