#!/usr/bin/env bash
# Installs VRSPH's build dependencies (Debian/Ubuntu packages) and builds it in build/.
# Usage: bash tools/setup.sh [extra cmake arguments]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make pkg-config libtinyxml2-dev libvtk9-dev libgtest-dev libbenchmark-dev libfftw3-dev
          libcli11-dev nlohmann-json3-dev python3-numpy python3-matplotlib)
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

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DVRSPH_WERROR=ON "${cuda_args[@]}" "$@"
cmake --build build -j"$(nproc)"
