#!/usr/bin/env bash
# Builds the GPU machine's programs here (nvcc, no GPU needed) and packs them into .device-bin/, laid
# out like a build folder, so that a device command carries them instead of spending ~130 s of
# device time on a build:
#   tools/pack-device-binaries.sh [SOURCE_DIR]      (default: this checkout; e.g. a `git archive`)
# Then carry `.gpu-deps` and `.device-bin`, and on the GPU machine, after unpacking the debs as usual
# (the two scripts below add .device-bin/lib to LD_LIBRARY_PATH themselves):
#   BUILD=.device-bin SKIP_BUILD=1 bash examples/cylinder2d/run-gpu-validation.sh 40 100 60
#   BUILD=.device-bin SKIP_BUILD=1 bash bench/run-device-bench.sh
# This should work (not yet tried there as of 2026-12-16): the GPU machine (Ubuntu 24.04, CUDA 13.0)
# has a newer glibc and libstdc++ than Debian 12, the CUDA runtime travels along
# (lib/libcudart.so.13), and TinyXML2 comes from .gpu-deps as for a build there. Check it there
# with `.device-bin/vrsph info` ("built (sm_90), device: ...") before relying on it.
set -euo pipefail
root=$(git rev-parse --show-toplevel)
src=$(realpath "${1:-$root}")
build="$root/build-devicepack"
dest="$root/.device-bin"
nvcc_args=()
command -v nvcc >/dev/null 2>&1 || nvcc_args+=(-DCMAKE_CUDA_COMPILER=/usr/local/cuda/bin/nvcc)
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DVRSPH_WITH_CUDA=ON -DVRSPH_WITH_VTK=OFF \
  -DVRSPH_BUILD_BENCH=ON -DCMAKE_CUDA_ARCHITECTURES=90 "${nvcc_args[@]}" >/dev/null
cmake --build "$build" -j"$(nproc)" --target vrsph vrsph-post vrsph-bench-gpu test_gpu_backend
rm -rf "$dest"
mkdir -p "$dest/bench" "$dest/tests" "$dest/postprocessing" "$dest/lib"
cp "$build/vrsph" "$dest/"
cp "$build/postprocessing/vrsph-post" "$dest/postprocessing/"
cp "$build/bench/vrsph-bench-gpu" "$dest/bench/"
cp "$build/tests/test_gpu_backend" "$dest/tests/"
strip "$dest/vrsph" "$dest/postprocessing/vrsph-post" "$dest/bench/vrsph-bench-gpu" "$dest/tests/test_gpu_backend"
cudart=$(ldd "$build/vrsph" | awk '/libcudart/ { print $3 }')
[ -n "$cudart" ] && cp -L "$cudart" "$dest/lib/"
if [ "$src" = "$root" ]; then git -C "$root" describe --always --dirty; else echo "$src"; fi >"$dest/SOURCE"
du -sh "$dest"
