#!/bin/bash
# Slurm batch script for mpswedge on a cluster. Submit from the repository root after
# building (bash tools/setup.sh, or cmake -S . -B build -G Ninja && ninja -C build):
#   sbatch --ntasks=128 --time=02:00:00 tools/slurm-mpswedge.sh wedge30 -dp 0.0025
# Arguments: the case, then any mpswedge or PETSc options. Output: out/<case>-<jobid>/.
#
# Wall-clock limits: the run gets -wall_time_limit (the job's time left minus a minute), so
# it stops in time with an HDF5 checkpoint and summary.json says "completed": "no". With
# RESUBMIT=1 the job then submits its continuation, which restarts from that checkpoint
# (on whatever rank count the new job gets). To resume by hand:
#   RESTART=out/wedge30-1234/snapshots/snap_000400.h5 sbatch tools/slurm-mpswedge.sh wedge30 -dp 0.0025
#SBATCH --job-name=mpswedge
#SBATCH --ntasks=64
#SBATCH --time=01:00:00
#SBATCH --output=mpswedge-%j.log
set -euo pipefail
case_name=${1:?usage: sbatch tools/slurm-mpswedge.sh CASE [options...]}
shift
cd "${SLURM_SUBMIT_DIR:-.}"
out=${OUT:-"out/${case_name}-${SLURM_JOB_ID:-local}"}
mkdir -p "$out"

# Seconds left in this job (squeue prints [D-]HH:MM:SS, MM:SS or UNLIMITED).
left=0
if [ -n "${SLURM_JOB_ID:-}" ]; then
  l=$(squeue -h -j "$SLURM_JOB_ID" -o %L 2>/dev/null || true)
  if [[ $l =~ ^(([0-9]+)-)?(([0-9]+):)?([0-9]+):([0-9]+)$ ]]; then
    left=$(( ${BASH_REMATCH[2]:-0} * 86400 + 10#${BASH_REMATCH[4]:-0} * 3600 + 10#${BASH_REMATCH[5]} * 60 + 10#${BASH_REMATCH[6]} ))
  fi
fi
limit=()
[ "$left" -gt 120 ] && limit=(-wall_time_limit $(( left - 60 )))
restart=()
[ -n "${RESTART:-}" ] && restart=(-restart "$RESTART")

# One rank per core. The PPE solve (BoomerAMG) is memory-bound: on wide nodes fewer ranks
# per node than cores can be faster; measure with -log_view (docs/scaling.md).
srun build/mpswedge -case "$case_name" -output_dir "$out" -log_view ":$out/log_view-${SLURM_JOB_ID:-local}.txt" \
  "${limit[@]}" "${restart[@]}" "$@"

if grep -q '"completed": "no' "$out/summary.json" && [ "${RESUBMIT:-0}" = 1 ]; then
  last=$(sed -n 's/.*"last_snapshot": "\(.*\)".*/\1/p' "$out/summary.json")
  echo "not finished: resubmitting from $last"
  OUT="$out" RESTART="$last" RESUBMIT=1 sbatch --export=ALL "$0" "$case_name" "$@"
fi
