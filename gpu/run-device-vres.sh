#!/usr/bin/env bash
# Variable resolution on the GPU machine, from packed programs (no build there), run from the
# repository root. Here first:
#   TESTS="test_physics_vres test_physics_vres_taylor_green test_physics_restart test_physics_vres_acoustic" \
#     bash tools/pack-device-binaries.sh          (packs test_gpu_vres too; writes .device-bin.tar.xz)
# then one device command per stage, carrying .gpu-deps, .device-bin.tar.xz and this script:
#   STAGE=twin    bash gpu/run-device-vres.sh   the VRes GPU-vs-CPU twin tests, the VRes physics tests
#                                               on VRSPH_TEST_BACKEND=gpu, the VRes restart test
#   STAGE=backend bash gpu/run-device-vres.sh   test_gpu_backend (the single-resolution twins)
#   STAGE=bench   bash gpu/run-device-vres.sh   vrsph-bench-gpu --vres (SIZES=1e6,1e7 by default)
#   STAGE=lts     bash gpu/run-device-vres.sh   the LTS physics tests on VRSPH_TEST_BACKEND=gpu
#                                               (identity with uniform stepping, Poiseuille LTS)
# STAGE=all (the default) runs the first three (the LTS twins are in test_gpu_vres). Logs under $OUT; a line per program with its result.
mkdir -p /tmp/deps; for f in .gpu-deps/*.deb; do dpkg -x "$f" /tmp/deps; done
export CMAKE_PREFIX_PATH=/tmp/deps/usr LD_LIBRARY_PATH=/tmp/deps/usr/lib/x86_64-linux-gnu
# B=build-device BUILD_THERE=1: build the programs there instead (16 cores, about 2 minutes of
# device time, from the working tree that travelled), for when no current pack exists.
B=${B:-.device-bin}
if [ "${BUILD_THERE:-0}" = 1 ]; then
  cmake -S . -B $B -DCMAKE_BUILD_TYPE=Release -DVRSPH_WITH_CUDA=ON -DVRSPH_WITH_VTK=OFF -DVRSPH_BUILD_BENCH=ON \
    -DCMAKE_CUDA_ARCHITECTURES=90 >$OUT/configure.log 2>&1 || { tail -20 $OUT/configure.log; exit 1; }
  t0=$(date +%s)
  # TARGETS narrows the build to what the stage runs (e.g. "test_gpu_vres test_physics_vres").
  cmake --build $B -j16 --target ${TARGETS:-vrsph vrsph-post vrsph-bench-gpu test_gpu_backend test_gpu_vres \
    test_physics_vres test_physics_vres_taylor_green test_physics_restart test_physics_vres_acoustic \
    test_physics_lts_identity test_physics_vres_poiseuille} \
    >$OUT/build.log 2>&1 ||
    { grep -E "error" -A3 $OUT/build.log | head -40; exit 1; }
  echo "build there: $(( $(date +%s) - t0 )) s"
fi
[ -d $B ] || { mkdir -p $B && tar -xJf $B.tar.xz -C $B; }
export LD_LIBRARY_PATH=$LD_LIBRARY_PATH:$(realpath $B/lib) VRSPH_SOURCE_DIR=$PWD
nvidia-smi --query-gpu=name --format=csv,noheader
$B/vrsph info | head -5
STAGE=${STAGE:-all}
run() { local name=$1; shift; local t0=$(date +%s); timeout ${TL:-300} "$@" > $OUT/$name.log 2>&1; local rc=$?;
  echo "$name rc $rc $(( $(date +%s) - t0 )) s $(grep -E '^\[  (PASSED|FAILED)  \]' $OUT/$name.log | tr '\n' ' ')"; }
if [ $STAGE = all ] || [ $STAGE = twin ]; then
  run gpu_vres $B/tests/test_gpu_vres
  grep -E "GPU - CPU|Failure" -A3 $OUT/gpu_vres.log | head -30
  VRSPH_TEST_BACKEND=gpu run phys_vres $B/tests/test_physics_vres
  grep -E "tank at|uniform flow|3D |subdomain|Failure" -A2 $OUT/phys_vres.log | head -40
  VRSPH_TEST_BACKEND=gpu run phys_vres_tg $B/tests/test_physics_vres_taylor_green
  grep -E "L1|decay|Failure" -A2 $OUT/phys_vres_tg.log | head -20
  VRSPH_TEST_BACKEND=gpu run restart_vres $B/tests/test_physics_restart --gtest_filter='*Variable*'
fi
if [ $STAGE = lts ]; then
  VRSPH_TEST_BACKEND=gpu run lts_identity $B/tests/test_physics_lts_identity
  grep -E "Failure" -A4 $OUT/lts_identity.log | head -20
  VRSPH_TEST_BACKEND=gpu run vres_poiseuille $B/tests/test_physics_vres_poiseuille
  grep -E "error|LTS|Failure" -A2 $OUT/vres_poiseuille.log | head -20
fi
if [ $STAGE = all ] || [ $STAGE = backend ]; then
  run gpu_backend $B/tests/test_gpu_backend
  grep -E "Failure" -A4 $OUT/gpu_backend.log | head -20
fi
if [ $STAGE = all ] || [ $STAGE = bench ]; then
  TL=400 run bench_vres $B/bench/vrsph-bench-gpu --vres --sizes ${SIZES:-1e6,1e7}
  cat $OUT/bench_vres.log | tail -12
fi
