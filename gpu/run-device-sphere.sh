#!/usr/bin/env bash
# The sphere at Re = 300 (examples/sphere3d) on a card, one sitting per call: the first call writes
# the case and starts the run, a later call on the same warm machine continues it from its checkpoint
# (the run folder lies under out/, which git ignores, so it stays between calls while the machine is
# held; a 3D checkpoint is too large to come back). Each sitting brings back the forces, the probes,
# run.json and the log as $OUT/NAME-sittingN.tgz, so that nothing is lost if the machine goes.
# From the repository root on the GPU machine, with a packed build (here first:
# DEST=.device-bin-s tools/pack-device-binaries.sh, then carry .gpu-deps and .device-bin-s.tar.xz):
#   B=.device-bin-s NAME=s25_on LTS=on WALL=520 CASE_ARGS="--ddx 3.125 --levels 3 --c0 10 \
#     --tmax 140 --timeout 20" bash gpu/run-device-sphere.sh
# TIMEMAX=T stops this sitting at simulated time T (the same run continues later to the case's end);
# SYNC=1 adds --sync-timing (per-subdomain times that hold, for bench/lts-speedup.py's achievable
# speed-up; it removes the overlap of host and device work, so time such a run on its own).
mkdir -p /tmp/deps; for f in .gpu-deps/*.deb; do dpkg -x "$f" /tmp/deps; done
export LD_LIBRARY_PATH=/tmp/deps/usr/lib/x86_64-linux-gnu
set -u
B=${B:-.device-bin-s}
NAME=${NAME:?NAME=run name}
LTS=${LTS:-on}
WALL=${WALL:-520}
OUT=${OUT:-/tmp/vrsph-device-sphere}
mkdir -p "$OUT" out/sphere
[ -d "$B" ] || { mkdir -p "$B" && tar -xJf "$B.tar.xz" -C "$B"; }
export LD_LIBRARY_PATH=$LD_LIBRARY_PATH:$(realpath "$B/lib")
card=$(nvidia-smi --query-gpu=name --format=csv,noheader | head -1)
run=out/sphere/$NAME
xml=out/sphere/$NAME.xml
[ -f "$xml" ] || python3 examples/sphere3d/make_case.py ${CASE_ARGS:?CASE_ARGS=make_case.py arguments} >"$xml"
sitting=$(($(ls "$run".sitting* 2>/dev/null | wc -l) + 1))
args=(run "$xml" -o "$run" --gpu --lts "$LTS" --wall-limit "$WALL" --progress-every 30)
[ -f "$run/checkpoint.vrc" ] && args+=(--restart "$run")
[ -n "${TIMEMAX:-}" ] && args+=(--timemax "$TIMEMAX")
[ "${SYNC:-0}" = 1 ] && args+=(--sync-timing)
echo "card: $card, build $(cat "$B/SOURCE"), $NAME sitting $sitting: vrsph ${args[*]}"
start=$(date +%s)
"$B/vrsph" "${args[@]}" >"$run.sitting$sitting.log" 2>&1
rc=$?
echo "rc=$rc after $(($(date +%s) - start)) s (0: reached the end, 5: wall limit, checkpoint written)"
grep -v '^ *$' "$run.sitting$sitting.log" | tail -4
files=$(cd "$run" && ls *.csv *.json run.log 2>/dev/null)
cp "$run".sitting*.log "$run/" 2>/dev/null
tar -czf "$OUT/$NAME-sitting$sitting.tgz" -C "$run" $files $(cd "$run" && ls *.sitting*.log) -C .. "$NAME.xml"
ls -la "$OUT"
