#!/usr/bin/env bash
# Nsight Compute on the interaction kernels of the 3D periodic box at 1e6 particles (the first
# launches: the priming IP and the IC of the first step). Prints the Speed-of-Light, compute,
# memory and occupancy sections, then the achieved FP64 FLOP/s (dadd + dmul + 2 dfma thread
# instructions / kernel time), the FP32 FLOP/s the same way, and DRAM throughput. Never fails the calling script: when ncu is
# missing or lacks permission to the GPU counters it says why and exits 0.
#
# usage: bench/run-ncu.sh [BUILD_DIR]   (default build-gpubench; needs bench/vrsph-bench-gpu)
# The kernels are fluidInteractionKernel<F> and boundInteractionKernel<F> (gpu/GpuInteraction.cuh);
# the periodic box has no walls, so only the fluid kernel runs there.
set -u
BUILD=${1:-build-gpubench}
BIN=$BUILD/bench/vrsph-bench-gpu
OUT=${OUT:-/tmp}/vrsph-ncu
mkdir -p "$OUT"
NCU=${NCU:-$(command -v ncu || true)}
[ -z "$NCU" ] && NCU=$(ls /usr/local/cuda/bin/ncu /usr/local/cuda*/nsight-compute*/ncu /opt/nvidia/nsight-compute/*/ncu 2>/dev/null | head -1)
if [ -z "$NCU" ]; then echo "run-ncu.sh: ncu not found (install Nsight Compute or set NCU=...): skipped"; exit 0; fi
if [ ! -x "$BIN" ]; then echo "run-ncu.sh: $BIN not built: skipped"; exit 0; fi
ARGS=(--cases periodicbox3d --sizes 1e6 --target 0.05 --budget 120)
KERNELS='regex:InteractionKernel'
echo "== ncu sections ($NCU)"
"$NCU" --kernel-name "$KERNELS" --launch-count 2 --section SpeedOfLight --section ComputeWorkloadAnalysis \
  --section MemoryWorkloadAnalysis --section Occupancy "$BIN" "${ARGS[@]}" > "$OUT/sections.txt" 2>&1
rc=$?
if grep -q "ERR_NVGPUCTRPERM\|permission" "$OUT/sections.txt"; then
  echo "run-ncu.sh: no permission to the GPU performance counters (ERR_NVGPUCTRPERM; needs root or"
  echo "  NVreg_RestrictProfilingToAdminUsers=0): skipped"; exit 0
fi
grep -v "^| \|^|-\|^#\|^$\|^Device\|^Ceilings\|^- \|^Total" "$OUT/sections.txt" | sed -n '1,200p'
[ $rc -ne 0 ] && echo "run-ncu.sh: ncu exited $rc (output in $OUT/sections.txt)"
echo
echo "== achieved FP64 FLOP/s and memory throughput"
M=gpu__time_duration.sum,sm__sass_thread_inst_executed_op_dadd_pred_on.sum,sm__sass_thread_inst_executed_op_dmul_pred_on.sum
M=$M,sm__sass_thread_inst_executed_op_dfma_pred_on.sum,dram__bytes.sum,dram__throughput.avg.pct_of_peak_sustained_elapsed
M=$M,sm__pipe_fp64_cycles_active.avg.pct_of_peak_sustained_active,lts__t_bytes.sum,l1tex__t_bytes.sum
# FP32 too: the mixed build's pair terms (docs/results/precision.md).
M=$M,sm__sass_thread_inst_executed_op_fadd_pred_on.sum,sm__sass_thread_inst_executed_op_fmul_pred_on.sum
M=$M,sm__sass_thread_inst_executed_op_ffma_pred_on.sum
"$NCU" --kernel-name "$KERNELS" --launch-count 2 --metrics "$M" --csv --page raw "$BIN" "${ARGS[@]}" \
  > "$OUT/metrics.csv" 2> "$OUT/metrics.err"
rc=$?
python3 - "$OUT/metrics.csv" <<'PY' || echo "run-ncu.sh: could not parse $OUT/metrics.csv (ncu rc $rc; see $OUT/metrics.err)"
import csv, sys
rows = [r for r in csv.reader(open(sys.argv[1])) if r]
head = next(i for i, r in enumerate(rows) if "Kernel Name" in r)
names, units = rows[head], rows[head + 1]
def num(s):
    return float(s.replace(",", "")) if s.strip() not in ("", "n/a") else 0.0
for r in rows[head + 2:]:
    d = dict(zip(names, r)); u = dict(zip(names, units))
    t = num(d["gpu__time_duration.sum"])
    t *= {"nsecond": 1e-9, "usecond": 1e-6, "msecond": 1e-3, "second": 1}.get(u["gpu__time_duration.sum"], 1e-9)
    fl = num(d["sm__sass_thread_inst_executed_op_dadd_pred_on.sum"]) + num(d["sm__sass_thread_inst_executed_op_dmul_pred_on.sum"]) \
        + 2 * num(d["sm__sass_thread_inst_executed_op_dfma_pred_on.sum"])
    f32 = num(d.get("sm__sass_thread_inst_executed_op_fadd_pred_on.sum", "0")) \
        + num(d.get("sm__sass_thread_inst_executed_op_fmul_pred_on.sum", "0")) \
        + 2 * num(d.get("sm__sass_thread_inst_executed_op_ffma_pred_on.sum", "0"))
    scale = {"byte": 1, "Kbyte": 1e3, "Mbyte": 1e6, "Gbyte": 1e9}
    dram = num(d["dram__bytes.sum"]) * scale.get(u["dram__bytes.sum"], 1)
    l2 = num(d["lts__t_bytes.sum"]) * scale.get(u["lts__t_bytes.sum"], 1)
    l1 = num(d["l1tex__t_bytes.sum"]) * scale.get(u["l1tex__t_bytes.sum"], 1)
    print(f"{d['Kernel Name'][:60]}: {t*1e3:.3f} ms, FP64 {fl:.3e} FLOP -> {fl/t/1e12:.2f} TFLOP/s, "
          f"FP64 pipe {d['sm__pipe_fp64_cycles_active.avg.pct_of_peak_sustained_active']}% active, "
          f"FP32 {f32:.3e} FLOP -> {f32/t/1e12:.2f} TFLOP/s; "
          f"DRAM {dram/t/1e9:.0f} GB/s ({d['dram__throughput.avg.pct_of_peak_sustained_elapsed']}% of peak), "
          f"L2 {l2/t/1e9:.0f} GB/s, L1 {l1/t/1e9:.0f} GB/s")
PY
exit 0
