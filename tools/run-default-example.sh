#!/usr/bin/env bash
# Fresh machine to a result: dependencies, build, and the default example, the reduced cylinder
# at Re = 100 (examples/cylinder2d/cylinder2d_ci.xml; particles generated inside the run): VTK
# output for ParaView, the drag and lift coefficients with the Strouhal number (vrsph-post),
# their plots, and the wake centreline profile. Output in out/cylinder2d/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
out=out/cylinder2d
post=build/postprocessing
./build/vrsph run examples/cylinder2d/cylinder2d_ci.xml -o "$out"
from=30  # the wake sheds from about t = 25; the run ends at t = 60
# One PSD segment over the window (0.99 of the rows: the uniform resampling holds a few fewer).
nseg=$(awk -F, -v t0="$from" 'NR > 1 && $1 >= t0 { n++ } END { print int(n * 0.99) }' "$out/forces.csv")
"$post/vrsph-post" forces "$out/forces.csv" --from "$from" --length 1 --velocity 1 --nseg "$nseg" \
  --json "$out/forces_stats.json" --psd "$out/cl_psd.csv"
/usr/bin/python3 "$post/plot_forces.py" "$out/forces.csv" --labels "D/dx = 10" --from "$from" \
  --psd "$out/cl_psd.csv" --length 1 --velocity 1 --fmax 0.6 --out "$out" --prefix cylinder
"$post/vrsph-post" probes "$out/probes.csv" --from "$from" --csv "$out/wake.csv" >/dev/null
/usr/bin/python3 "$post/plot_probes.py" "$out/wake.csv" --field vx vz --axis x --out "$out/wake.png"
echo "ParaView: open $out/parts.pvd; coefficients: $out/forces_stats.json (St about 0.187, Cd about 1.56 at this"
echo "resolution; reference St 0.165, Cd 1.35); plots: $out/cylinder_coefficients.png, $out/cylinder_cl_psd.png,"
echo "$out/wake.png; summary: $out/run.json"
