#!/usr/bin/env bash
# The whole test suite: set up and build, then every test under ctest (each under mpiexec).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd build
ctest --output-on-failure -j 2 --timeout 1500
