#!/bin/bash
# The same run with two option sets that must not change the answer (only the way to it):
# the force history must agree within TOL relative, row by row.
# Usage: compare_options.sh TOL OUTDIR MPIEXEC MPSWEDGE RANKS "OPTIONS A" "OPTIONS B" [common options...]
set -euo pipefail
tol=$1 out=$2 mpiexec=$3 exe=$4 ranks=$5 a=$6 b=$7
shift 7
for v in a b; do
  opts=$a; [ $v = b ] && opts=$b
  # shellcheck disable=SC2086 # the option sets are word lists
  "$mpiexec" --oversubscribe -n "$ranks" "$exe" "$@" $opts -output_dir "$out/$v" -progress_interval 1000 > "$out.$v.log" 2>&1 ||
    { echo "run with '$opts' failed:"; tail -20 "$out.$v.log"; exit 1; }
done
awk -F, -v tol="$tol" -v label="\"$a\" vs \"$b\"" -f "$(dirname "$0")/compare_force.awk" \
  "$out/a/force.csv" "$out/b/force.csv"
