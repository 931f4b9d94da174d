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
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 1800 -LE physics || rc=1
OMP_NUM_THREADS=1 ctest --test-dir build --output-on-failure -j"$jobs" --timeout 1800 -L physics || rc=1
exit $rc
