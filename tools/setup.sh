#!/usr/bin/env bash
# Installs what mpswedge needs from Debian 12 (only what is missing), then configures and
# builds it in build/. Idempotent; run as root or through sudo.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake ninja-build pkg-config
          petsc-dev libhypre-dev libopenmpi-dev openmpi-bin libhdf5-openmpi-dev hdf5-tools
          libmetis-dev catch2
          python3-numpy python3-matplotlib python3-h5py python3-scipy)  # tools/ and tests use Debian's /usr/bin/python3
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > build.log 2>&1 || { cat build.log; exit 1; }
ninja -C build >> build.log 2>&1 || { tail -50 build.log; exit 1; }
echo "setup: built build/mpswedge, build/mpswedge-post and build/tests/mpswedge_tests"
