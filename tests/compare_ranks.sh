#!/bin/bash
# The same run on 1, 2 and 3 ranks: the force history must agree within TOL relative, row by
# row, and the 3-rank run must end with exactly the particle ids it started with.
# Usage: compare_ranks.sh TOL OUTDIR MPIEXEC MPSWEDGE [options...]
set -euo pipefail
tol=$1 out=$2 mpiexec=$3 exe=$4
shift 4
for n in 1 2 3; do
  "$mpiexec" --oversubscribe -n $n "$exe" "$@" -output_dir "$out/ranks$n" -progress_interval 1000 > "$out.ranks$n.log" 2>&1 ||
    { echo "run on $n ranks failed:"; tail -20 "$out.ranks$n.log"; exit 1; }
done
for n in 2 3; do
  # Column 3 is Fy. Relative difference per row, floored at 1e-12 of the largest |Fy|.
  awk -F, -v tol="$tol" -v n="$n" '
    FNR == 1 { next }
    NR == FNR { a[FNR] = $3; m = ($3 > m ? $3 : (-$3 > m ? -$3 : m)); next }
    { d = $3 - a[FNR]; d = d < 0 ? -d : d; r = a[FNR] < 0 ? -a[FNR] : a[FNR];
      if (r < 1e-12 * m) r = 1e-12 * m; if (d / r > worst) worst = d / r; rows++ }
    END { printf "1 vs %d ranks: %d rows, max relative difference of Fy %.3e (tolerance %g)\n", n, rows, worst, tol;
          exit !(rows > 0 && rows == FNR - 1 && worst <= tol) }' "$out/ranks1/force.csv" "$out/ranks$n/force.csv"
done
rows1=$(wc -l < "$out/ranks1/force.csv")
for n in 2 3; do
  [ "$(wc -l < "$out/ranks$n/force.csv")" = "$rows1" ] || { echo "force.csv of $n ranks has a different length"; exit 1; }
done
grep -q '"particle_ids": "identical to the start"' "$out/ranks3/summary.json" ||
  { echo "3 ranks: the particle ids changed"; grep particle_ids "$out/ranks3/summary.json"; exit 1; }
grep -q '"ranks": 3' "$out/ranks3/summary.json"
echo "3 ranks: particle ids identical to the start"
