#!/usr/bin/env bash
# Fresh machine to test results: dependencies, build, the whole GoogleTest suite through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
# Per-test limit: the reduced cylinder (to t = 40) takes about 4 minutes on a usual 2-core runner
# and about 14 on a 2-core machine 3.4x slower (2026-12-16); a hang still ends.
ctest --test-dir build --output-on-failure -j1 --timeout 1800
