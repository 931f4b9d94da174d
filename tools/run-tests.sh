#!/usr/bin/env bash
# Fresh machine to test results: dependencies, build, the whole GoogleTest suite through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
ctest --test-dir build --output-on-failure -j1 --timeout 900
