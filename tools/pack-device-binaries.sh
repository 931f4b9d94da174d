#!/usr/bin/env bash
# Builds the GPU machine's programs here (nvcc, no GPU needed) and packs them into .device-bin/, laid
# out like a build folder, so that a device command carries them instead of spending ~130 s of
# device time on a build:
#   tools/pack-device-binaries.sh [SOURCE_DIR]      (default: this checkout; e.g. a `git archive`)
# Then carry `.gpu-deps` and `.device-bin`, and on the GPU machine, after unpacking the debs as usual
# (the two scripts below add .device-bin/lib to LD_LIBRARY_PATH themselves):
#   BUILD=.device-bin SKIP_BUILD=1 bash examples/cylinder2d/run-gpu-validation.sh 40 100 60
#   BUILD=.device-bin SKIP_BUILD=1 bash bench/run-device-bench.sh
# They run there (done on an H200, 2026-12-17): the GPU machine (Ubuntu 24.04, CUDA 13.0) has a newer
# glibc and libstdc++ than Debian 12, the CUDA runtime travels along (lib/libcudart.so.13), and
# TinyXML2 comes from .gpu-deps as for a build there. `.device-bin/vrsph info` says whether the
# device was found.
# TESTS="test_a test_b" adds those test programs (e.g. the VRes physics tests alone).
# PHYSICS_TESTS=1 adds the physics tests (tests/test_physics_*, for VRSPH_TEST_BACKEND=gpu):
# .device-bin then outgrows what a command carries (64 MiB); it is always also packed as
# .device-bin.tar.xz (22 MB with them) to carry instead; the gpu/run-device-*.sh scripts unpack it.
set -euo pipefail
root=$(git rev-parse --show-toplevel)
src=$(realpath "${1:-$root}")
# PRECISION=mixed builds and packs the mixed-precision set (build-devicepack-mixed, into
# .device-bin-mixed unless DEST says otherwise). BUILD=folder reuses an existing CUDA build folder
# (VTK off; its own precision and options stay); DEST=name packs into another folder.
precision=${PRECISION:-double}
build=${BUILD:+$(realpath "$BUILD")}
if [ "$precision" = double ]; then build=${build:-$root/build-devicepack}; else build=${build:-$root/build-devicepack-$precision}; fi
[ "$precision" = double ] || DEST=${DEST:-.device-bin-$precision}
# A build folder per source tree: CMake refuses a folder configured from another one.
[ -n "${BUILD:-}" ] || [ "$src" = "$root" ] || build="$root/build-devicepack-$(basename "$src")"
dest="$root/${DEST:-.device-bin}"
nvcc_args=()
command -v nvcc >/dev/null 2>&1 || nvcc_args+=(-DCMAKE_CUDA_COMPILER=/usr/local/cuda/bin/nvcc)
[ -n "${BUILD:-}" ] || cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DVRSPH_WITH_CUDA=ON -DVRSPH_WITH_VTK=OFF \
  -DVRSPH_BUILD_BENCH=ON -DCMAKE_CUDA_ARCHITECTURES=90 -DVRSPH_PRECISION="$precision" "${nvcc_args[@]}" >/dev/null
physics=()
if [ "${PHYSICS_TESTS:-0}" = 1 ]; then
  mapfile -t physics < <(cd "$src/tests" && ls test_physics_*.cpp | sed 's/\.cpp$//')
fi
read -r -a extra <<<"${TESTS:-}"
physics+=("${extra[@]}")
# The timeline library (bench/gpu-timeline) where CMake found CUPTI. (The target list is read whole:
# grep -q on the pipe would end it early, and pipefail would take cmake's broken pipe for a no.)
timeline=()
targets=$(cmake --build "$build" --target help)
grep -qw vrsph-gpu-timeline <<<"$targets" && timeline=(vrsph-gpu-timeline)
cmake --build "$build" -j"$(nproc)" --target vrsph vrsph-post vrsph-bench-gpu test_gpu_backend test_gpu_vres \
  "${timeline[@]}" "${physics[@]}"
rm -rf "$dest" "$dest.tar.xz"
mkdir -p "$dest/bench" "$dest/tests" "$dest/postprocessing" "$dest/lib"
cp "$build/vrsph" "$dest/"
cp "$build/postprocessing/vrsph-post" "$dest/postprocessing/"
cp "$build/bench/vrsph-bench-gpu" "$dest/bench/"
for t in test_gpu_backend test_gpu_vres "${physics[@]}"; do cp "$build/tests/$t" "$dest/tests/"; done
strip "$dest/vrsph" "$dest/postprocessing/vrsph-post" "$dest/bench/vrsph-bench-gpu" "$dest"/tests/*
cudart=$(ldd "$build/vrsph" | awk '/libcudart/ { print $3 }')
[ -n "$cudart" ] && cp -L "$cudart" "$dest/lib/"
# The timeline library and the CUPTI it was linked with.
if [ ${#timeline[@]} -gt 0 ]; then
  cp "$build/bench/libvrsph-gpu-timeline.so" "$dest/lib/"
  cupti=$(ldd "$build/bench/libvrsph-gpu-timeline.so" | awk '/libcupti/ { print $3 }')
  [ -n "$cupti" ] && cp -L "$cupti" "$dest/lib/"
fi
if [ "$src" = "$root" ]; then git -C "$root" describe --always --dirty; else echo "$src"; fi >"$dest/SOURCE"
du -sh "$dest"
# Packed too (xz, about a fifth): two sets of programs unpacked outgrow what a command carries.
tar -cJf "$dest.tar.xz" -C "$dest" .
ls -la "$dest.tar.xz"
