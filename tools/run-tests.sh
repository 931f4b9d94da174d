#!/usr/bin/env bash
# Fresh machine to test results: dependencies, build, the whole GoogleTest suite through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
jobs=$(nproc)
# The unit tests with OpenMP's default thread count (their parallel loops run threaded). The
# physics tests one thread each, as many at once as there are cores: a 2D run of a few thousand
# particles scales poorly over threads (two single-threaded tests at once took 0.84x the time of
# the same two one after the other with 2 threads each, 2026-12-21), and the state does not
# depend on the thread count (max reductions only; the body-load sums are outputs).
# Per-test limit: the reduced cylinder (to t = 24) takes about 4 minutes single-threaded on a
# usual 2-core runner and twice that on a slow day; a hang still ends.
rc=0
# The "long" tests (tests/test_long_*, 1e5-step runs) are left to be run by hand: ctest -L long.
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 1800 -LE "physics|long" || rc=1
OMP_NUM_THREADS=1 ctest --test-dir build --output-on-failure -j"$jobs" --timeout 1800 -L physics || rc=1

# The mixed-precision build (-DVRSPH_PRECISION=mixed, docs/results/precision.md) on the CPU: the
# tests of what the precision changes (the physics functions and their tolerances in ulps of
# float, the integrator, I/O and checkpoints, the drivers and the VRes zone rules) and short
# physics runs (restart bit identity, with VRes and LTS too, LTS identity, Taylor-Green's decay
# rate: the case where float shows, docs/results/precision.md). At -O1,
# which rounds as -O3 does (no fast-math, no FMA on x86-64's baseline) and builds in half the time.
# The whole of the mixed build's physics suite passes too (precision.md), and the twin tests'
# rounding-growth measurements run with the mixed GPU programs (gpu/run-device-precision.sh), but
# CI's 25 minutes hold one full suite. VRSPH_TEST_MIXED=0 leaves this out.
if [ "${VRSPH_TEST_MIXED:-1}" = 1 ]; then
  mixed_targets=(test_eos test_kernels test_pair_terms test_integrator test_point_interpolation test_neighbour_search
                 test_io test_driver test_schedule test_vres_zone test_vres_generation test_physics_restart
                 test_physics_lts_identity test_physics_taylor_green)
  gen_args=()
  if [ ! -f build-mixed/CMakeCache.txt ] && command -v ninja >/dev/null 2>&1; then gen_args+=(-G Ninja); fi
  cmake -S . -B build-mixed "${gen_args[@]}" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O1 -DVRSPH_PRECISION=mixed \
    -DVRSPH_WITH_CUDA=OFF -DVRSPH_WITH_VTK=OFF -DVRSPH_BUILD_BENCH=OFF -DVRSPH_WERROR=ON >/dev/null
  cmake --build build-mixed -j"$jobs" --target "${mixed_targets[@]}"
  # Programs not built register as *_NOT_BUILT; the plot-script test needs vrsph-post.
  ctest --test-dir build-mixed --output-on-failure -j"$jobs" --timeout 1800 -LE "physics|long" \
    -E "NOT_BUILT|post_plot_scripts" || rc=1
  OMP_NUM_THREADS=1 ctest --test-dir build-mixed --output-on-failure -j"$jobs" --timeout 1800 -L physics \
    -E NOT_BUILT -R "LtsIdentity|Restart.BitIdentical|Restart.VariableResolutionWithLocal|Restart.Sigint|TaylorGreen.DecayRate" \
    || rc=1
fi
exit $rc
