#!/usr/bin/env bash
# Fresh machine to test results: dependencies, build, the whole GoogleTest suite through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
# Per-test limit: the reduced cylinder (to t = 30) takes about 3 minutes on a usual 2-core runner
# and about 9 on this 2-core machine on a slow day (2026-12-17); a hang still ends.
ctest --test-dir build --output-on-failure -j1 --timeout 1800
