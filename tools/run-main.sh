#!/usr/bin/env bash
# The main job: set up and build, then run the 45 deg wedge of the paper and print its
# force coefficient beside the reference models. Extra arguments go to mpswedge.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ranks=${MPSWEDGE_RANKS:-2}
extra=()
[ "$ranks" -gt "$(nproc)" ] && extra=(--oversubscribe)  # more ranks than cores: allowed, slow
exec mpirun "${extra[@]}" -n "$ranks" build/mpswedge -case wedge45 "$@"
