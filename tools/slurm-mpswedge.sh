#!/bin/bash
# Slurm batch script for mpswedge on a cluster. Submit from the repository root after
# building (cmake -S . -B build -G Ninja && ninja -C build), for example:
#   sbatch --nodes=2 --ntasks-per-node=64 --time=02:00:00 tools/slurm-mpswedge.sh wedge30 -dp 0.0025
# Arguments: the case, then any mpswedge or PETSc options. Output goes to
# out/<case>-<jobid>/ with the solver's log beside it.
#SBATCH --job-name=mpswedge
#SBATCH --ntasks=64
#SBATCH --time=01:00:00
#SBATCH --output=mpswedge-%j.log
set -euo pipefail
case_name=${1:?usage: sbatch tools/slurm-mpswedge.sh CASE [options...]}
shift
cd "${SLURM_SUBMIT_DIR:-.}"
out="out/${case_name}-${SLURM_JOB_ID:-local}"
mkdir -p "$out"
# One rank per core; the PPE (BoomerAMG) is memory-bound, so fully packed nodes may run
# better with --ntasks-per-node below the core count (measure with -log_view).
# Restart after a wall-clock limit comes with the HDF5 snapshot issue; until then a job
# must fit in its time limit (docs/scaling.md estimates the time per step).
srun build/mpswedge -case "$case_name" -output_dir "$out" -log_view ":$out/log_view.txt" "$@"
