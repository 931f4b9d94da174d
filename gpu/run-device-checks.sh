mkdir -p /tmp/deps; for f in .gpu-deps/*.deb; do dpkg -x "$f" /tmp/deps; done
export CMAKE_PREFIX_PATH=/tmp/deps/usr LD_LIBRARY_PATH=/tmp/deps/usr/lib/x86_64-linux-gnu
# Checks the CUDA backend on a GPU machine (run from the repository root; docs/gpu.md):
#   1. configures and builds with the CUDA backend (sm_90, no VTK, no benchmarks), timing the
#      GPU library alone and the whole build;
#   2. `vrsph info` (must name the GPU);
#   3. the GPU tests (tests/test_gpu_backend.cpp: GPU against CPU after N steps, restarts), then
#      the CPU unit tests (ctest -L unit, the GPU ones left out as they just ran);
#   4. every example (and a finer 2D and 3D dam break, sized for a GPU) for a short --timemax on
#      --gpu and on the CPU, and prints a table (case, backend, steps, wall s, particle-steps/s).
# Logs and every run.json go under $OUT (default /tmp/vrsph-device-checks). Exit status: 0 when
# the build, the GPU tests, the unit tests and every run passed.
set -uo pipefail
OUT=${OUT:-/tmp/vrsph-device-checks}
mkdir -p "$OUT"
BUILD=${BUILD:-build-device}
JOBS=${JOBS:-16}
status=0
note() { echo "== $*" | tee -a "$OUT/summary.txt"; }

nvidia-smi >"$OUT/nvidia-smi.txt" 2>&1 && head -15 "$OUT/nvidia-smi.txt"

cuda_args=()
if ! command -v nvcc >/dev/null 2>&1 && [ -x /usr/local/cuda/bin/nvcc ]; then
  cuda_args+=(-DCMAKE_CUDA_COMPILER=/usr/local/cuda/bin/nvcc)
fi

# 1. Build.
if ! cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DVRSPH_WERROR=ON -DVRSPH_WITH_CUDA=ON -DVRSPH_WITH_VTK=OFF \
    -DVRSPH_BUILD_BENCH=OFF -DCMAKE_CUDA_ARCHITECTURES=90 "${cuda_args[@]}" >"$OUT/configure.log" 2>&1; then
  tail -30 "$OUT/configure.log"
  note "configure FAILED (see configure.log)"
  exit 1
fi
t0=$(date +%s)
cmake --build "$BUILD" -j"$JOBS" --target vrsph_lib >"$OUT/build.log" 2>&1
t1=$(date +%s)
cmake --build "$BUILD" -j"$JOBS" --target vrsph_gpu >>"$OUT/build.log" 2>&1
t2=$(date +%s)
if ! cmake --build "$BUILD" -j"$JOBS" >>"$OUT/build.log" 2>&1; then
  grep -E "error|Error" -A5 "$OUT/build.log" | head -60
  note "build FAILED (see build.log)"
  exit 1
fi
t3=$(date +%s)
note "build ok: vrsph_gpu $((t2 - t1)) s at -j$JOBS, whole build $((t3 - t0)) s"

# 2. What vrsph sees.
"$BUILD/vrsph" info | tee "$OUT/info.txt"
grep -q "device:" "$OUT/info.txt" || { note "vrsph info names no GPU"; status=1; }

# 3. Tests.
if "$BUILD/tests/test_gpu_backend" >"$OUT/test_gpu_backend.log" 2>&1; then
  note "GPU tests passed ($(grep -c '^\[       OK \]' "$OUT/test_gpu_backend.log") ok, $(grep -c '^\[  SKIPPED \]' "$OUT/test_gpu_backend.log") skipped lines)"
else
  note "GPU tests FAILED (see test_gpu_backend.log)"
  status=1
fi
grep -E "GPU - CPU|one-ulp|FAILED|Skipped|no CUDA" "$OUT/test_gpu_backend.log" | head -40
if (cd "$BUILD" && ctest -L unit -E 'GpuVsCpu|GpuRunCommand|RoundingGrowth' -j8 --output-on-failure) \
    >"$OUT/ctest_unit.log" 2>&1; then
  note "CPU unit tests passed: $(grep -E 'tests passed' "$OUT/ctest_unit.log")"
else
  note "CPU unit tests FAILED (see ctest_unit.log)"
  grep -E "Failed|\*\*\*" "$OUT/ctest_unit.log" | head -20
  status=1
fi

# 4. Example runs, GPU and CPU. case:xml:timemax (timemax for a few hundred steps).
mkdir -p "$OUT/cases"
sed 's/dp="0.01"/dp="0.0025"/' examples/dambreak2d/dambreak2d.xml >"$OUT/cases/dambreak2d_fine.xml"
sed 's/dp="0.02"/dp="0.01"/' examples/dambreak3d/dambreak3d.xml >"$OUT/cases/dambreak3d_fine.xml"
runs=(
  "hydrostatic2d:examples/hydrostatic2d/hydrostatic2d.xml:0.05"
  "poiseuille2d:examples/poiseuille2d/poiseuille2d.xml:0.02"
  "taylorgreen2d:examples/taylorgreen2d/taylorgreen2d.xml:0.3"
  "dambreak2d:examples/dambreak2d/dambreak2d.xml:0.05"
  "dambreak3d:examples/dambreak3d/dambreak3d.xml:0.1"
  "dambreak2d_fine:$OUT/cases/dambreak2d_fine.xml:0.01"
  "dambreak3d_fine:$OUT/cases/dambreak3d_fine.xml:0.02"
)
rows=()
for r in "${runs[@]}"; do
  IFS=: read -r name xml tmax <<<"$r"
  for backend in gpu cpu; do
    dir="$OUT/runs/${name}_$backend"
    rm -rf "$dir"
    flag=()
    [ "$backend" = gpu ] && flag=(--gpu)
    "$BUILD/vrsph" run "$xml" -o "$dir" --timemax "$tmax" -q --checkpoint-every 1e9 "${flag[@]}" >"$OUT/run_${name}_$backend.log" 2>&1
    rc=$?
    if [ $rc -ne 0 ]; then
      note "run $name on $backend FAILED (exit $rc, see run_${name}_$backend.log)"
      tail -5 "$OUT/run_${name}_$backend.log"
      status=1
    fi
    [ -f "$dir/run.json" ] && cp "$dir/run.json" "$OUT/run_${name}_$backend.json"
    rows+=("$name $backend $rc $OUT/run_${name}_$backend.json")
  done
done
# The frames of the runs are not needed back: keep the run.json copies only.
rm -rf "$OUT/runs"

echo
echo "Summary:"
cat "$OUT/summary.txt"
echo
python3 - "${rows[@]}" <<'EOF' || printf '%s\n' "${rows[@]}"
import json, sys
print(f"{'case':<18} {'backend':<7} {'particles':>9} {'steps':>6} {'wall s':>8} {'particle-steps/s':>17}  status")
for row in sys.argv[1:]:
    name, backend, rc, path = row.split(" ", 3)
    try:
        j = json.load(open(path))
        n = j["particles"]["final_total"]
        steps = j["steps"]["global"]
        wall = j["wall_seconds"]["total"]
        rate = j["throughput"]["particle_steps_per_second"]
        print(f"{name:<18} {backend:<7} {n:>9} {steps:>6} {wall:>8.2f} {rate:>17.3e}  {j['status']}")
    except Exception as e:
        print(f"{name:<18} {backend:<7} {'-':>9} {'-':>6} {'-':>8} {'-':>17}  exit {rc} ({e.__class__.__name__})")
EOF
exit $status
