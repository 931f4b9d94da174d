#!/usr/bin/env bash
# Installs VRSPH's build dependencies (Debian/Ubuntu packages) and builds it in build/.
# Usage: bash tools/setup.sh [extra cmake arguments]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make ninja-build pkg-config libtinyxml2-dev libvtk9-dev libgtest-dev libbenchmark-dev libfftw3-dev
          libcli11-dev nlohmann-json3-dev zlib1g-dev python3-numpy python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The GPU backend builds when nvcc is found; CUDA's default location is often not on PATH.
cuda_args=()
if ! command -v nvcc >/dev/null 2>&1 && [ -x /usr/local/cuda/bin/nvcc ]; then
  cuda_args+=(-DCMAKE_CUDA_COMPILER=/usr/local/cuda/bin/nvcc)
fi

# Ninja for a new build folder: it compiles a target's files while the libraries it links are still
# being built, where make waits for each library first (on 2 cores the build took 10 minutes
# with make, most of it one core idle behind the longest file). An existing folder keeps its
# generator.
gen_args=()
if [ ! -f build/CMakeCache.txt ] && command -v ninja >/dev/null 2>&1; then
  gen_args+=(-G Ninja)
fi

cmake -S . -B build "${gen_args[@]}" -DCMAKE_BUILD_TYPE=Release -DVRSPH_WERROR=ON "${cuda_args[@]}" "$@"
cmake --build build -j"$(nproc)"
