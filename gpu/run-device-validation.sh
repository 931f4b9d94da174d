mkdir -p /tmp/deps; for f in .gpu-deps/*.deb; do dpkg -x "$f" /tmp/deps; done
export CMAKE_PREFIX_PATH=/tmp/deps/usr LD_LIBRARY_PATH=/tmp/deps/usr/lib/x86_64-linux-gnu
# Physics validation and throughput on the GPU machine (run from the repository root):
#   1. builds with the CUDA backend and the benchmarks (no VTK there);
#   2. the physics tests (hydrostatic, Poiseuille, Taylor-Green, dam break, restart) on the GPU
#      backend (VRSPH_TEST_BACKEND=gpu): the same assertions as on the CPU; and the Taylor-Green
#      resolution study on the GPU;
#   3. vrsph-bench-gpu (throughput, ceilings) and bench/run-ncu.sh (ncu on the interaction kernel).
# Results under $OUT; a short table last.
# BUILD=.device-bin SKIP_BUILD=1: programs packed here by `PHYSICS_TESTS=1 tools/pack-device-binaries.sh`
# (carry .device-bin.tar.xz; it is unpacked when .device-bin is absent) instead of a build (~130 s).
set -uo pipefail
OUT=${OUT:-/tmp/vrsph-device-validation}
mkdir -p "$OUT"
BUILD=${BUILD:-build-device}
if [ "${SKIP_BUILD:-0}" = 1 ]; then
  [ -d "$BUILD" ] || { mkdir -p "$BUILD" && tar -xJf "$BUILD.tar.xz" -C "$BUILD"; } || exit 1
  [ -d "$BUILD/lib" ] && export LD_LIBRARY_PATH="${LD_LIBRARY_PATH:+$LD_LIBRARY_PATH:}$(realpath "$BUILD/lib")"
  export VRSPH_SOURCE_DIR=$PWD  # the tests' cases, from this copy of the checkout
  echo "packed programs from $(cat "$BUILD/SOURCE" 2>/dev/null)"
else
  cuda_args=()
  command -v nvcc >/dev/null 2>&1 || cuda_args+=(-DCMAKE_CUDA_COMPILER=/usr/local/cuda/bin/nvcc)
  cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DVRSPH_WITH_CUDA=ON -DVRSPH_WITH_VTK=OFF \
    -DCMAKE_CUDA_ARCHITECTURES=90 "${cuda_args[@]}" >"$OUT/configure.log" 2>&1 || { tail -20 "$OUT/configure.log"; exit 1; }
  cmake --build "$BUILD" -j16 >"$OUT/build.log" 2>&1 || { grep -E "error" -A3 "$OUT/build.log" | head -40; exit 1; }
fi

"$BUILD/tests/test_gpu_backend" >"$OUT/test_gpu_backend.log" 2>&1
gpu_tests_rc=$?
physics_rc=skipped
if [ -z "${SKIP_PHYSICS:-}" ]; then
  if [ -f "$BUILD/CTestTestfile.cmake" ]; then
    ( cd "$BUILD" && VRSPH_TEST_BACKEND=gpu ctest -L physics -V --timeout 400 ) >"$OUT/physics_gpu.log" 2>&1
    physics_rc=$?
  else  # packed: no ctest files, the test programs one after another
    physics_rc=0
    for t in "$BUILD"/tests/test_physics_*; do
      [ -x "$t" ] || { echo "no physics tests in $BUILD: pack with PHYSICS_TESTS=1"; physics_rc=1; continue; }
      VRSPH_TEST_BACKEND=gpu timeout 400 "$t" || physics_rc=1
    done >"$OUT/physics_gpu.log" 2>&1
  fi
  VRSPH_TEST_BACKEND=gpu "$BUILD/tests/test_physics_taylor_green" --gtest_also_run_disabled_tests \
    --gtest_filter='*Resolution*' >"$OUT/tg_resolution_gpu.log" 2>&1
fi

if [ -x "$BUILD/bench/vrsph-bench-gpu" ]; then
  timeout 300 "$BUILD/bench/vrsph-bench-gpu" --json "$OUT/gpu_bench.json" >"$OUT/gpu_bench.md" 2>"$OUT/gpu_bench.err"
  echo "bench rc=$?" >>"$OUT/gpu_bench.err"
fi
if [ -f bench/run-ncu.sh ]; then
  timeout 150 bash bench/run-ncu.sh "$BUILD" >"$OUT/ncu.txt" 2>&1
fi

echo "== GPU-vs-CPU tests (rc=$gpu_tests_rc):"
grep -E "GPU - CPU|PASSED|FAILED" "$OUT/test_gpu_backend.log" | head -12
echo "== physics tests on the GPU backend (rc=$physics_rc):"
grep -E "no physics tests|hydrostatic:|poiseuille:|taylor-green|dam break:|tests passed|tests failed|Failed|^\[  (PASSED|FAILED) " "$OUT/physics_gpu.log" | sed 's/^[0-9]*: //'
echo "== Taylor-Green resolution study (GPU):"
grep -E "taylor-green" "$OUT/tg_resolution_gpu.log"
echo "== ncu:"
tail -25 "$OUT/ncu.txt" 2>/dev/null
echo "== GPU throughput:"
tail -45 "$OUT/gpu_bench.md" 2>/dev/null; tail -3 "$OUT/gpu_bench.err"
