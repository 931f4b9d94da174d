#!/usr/bin/env bash
# Fresh machine to a result: dependencies, build, the 2D dam break run (particles generated
# inside the run), VTK output for ParaView, and the surge front against Martin & Moyce as a
# table and a plot. Output in out/dambreak2d/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
out=out/dambreak2d
./build/vrsph run examples/dambreak2d/dambreak2d.xml -o "$out" --timemax 0.6
/usr/bin/python3 postprocessing/dambreak_front.py "$out/diagnostics.csv" --width 0.2 --length 1.0 --out "$out"
echo "ParaView: open $out/parts.pvd; summary: $out/run.json; front plot: $out/dambreak_front.png"
