#!/bin/bash
# Snapshot, restart and post-processing checks on one 2-rank run of wedge45 at dp 0.02.
# Usage: snapshot_checks.sh MODE DIR MPIEXEC MPSWEDGE MPSWEDGE_POST SOURCE_DIR
#   run            the 2-rank run with snapshots every 25 steps (the fixture)
#   restart_same   restart at step 50 on 2 ranks: force.csv and the energy budget identical, byte for byte
#   restart_other  restart at step 50 on 1 and on 3 ranks: Fy within 1e-6 relative
#   restart_allowed  restart at step 50 with a changed physics option and -restart_allow_changes
#   restart_older  the same from a file without the attributes added to version 2 later
#   restart_before_scheme  a file without the scheme's attributes reads as the paper scheme's,
#                  and one with the older consistent_wall_slip 1 as slip walls: both refused
#   post           mpswedge-post reproduces force.csv within 1e-10 relative
#   xdmf           the XDMF parses and every dataset it names exists with its shape
#   bad_files      prepares a truncated, a text and a foreign HDF5 file for the bad-input tests
#   bad_restart_keeps_output  a failed -restart into a run's directory leaves its force.csv as it was
set -euo pipefail
mode=$1 dir=$2 mpiexec=$3 exe=$4 post=$5 src=$6
opts=(-case wedge45 -dp 0.02 -dt 0.0008 -t_end 0.08 -ppe_ksp_rtol 1e-12 -progress_interval 1000 -energy_budget)
run() { "$mpiexec" --oversubscribe "$@"; }
compare() {  # compare.sh A B TOL: Fy (column 3) row by row
  awk -F, -v tol="$3" 'FNR == 1 { next } NR == FNR { a[FNR] = $3; next }
    { d = $3 - a[FNR]; d = d < 0 ? -d : d; r = a[FNR] < 0 ? -a[FNR] : a[FNR]; if (r < 1e-9) r = 1e-9;
      if (d / r > w) w = d / r; n++ }
    END { printf "%d rows, max relative difference of Fy %.3e (tolerance %g)\n", n, w, tol; exit !(n == 100 && w <= tol) }' "$1" "$2"
}
case $mode in
  run)
    rm -rf "$dir" && mkdir -p "$dir"
    run -n 2 "$exe" "${opts[@]}" -output_interval 0 -output_interval_steps 25 -output_dir "$dir/full" > "$dir/full.log"
    ls "$dir/full/snapshots"
    ;;
  restart_same)
    run -n 2 "$exe" "${opts[@]}" -restart "$dir/full/snapshots/snap_000050.h5" -output_dir "$dir/r2" > "$dir/r2.log"
    grep "restart from" "$dir/r2.log"
    cmp "$dir/full/force.csv" "$dir/r2/force.csv" && echo "restart on 2 ranks: force.csv identical to the uninterrupted run"
    # The energy budget over the window continues across the restart (step 50 is inside it).
    a=$(grep '"energy_budget_window"' "$dir/full/summary.json") b=$(grep '"energy_budget_window"' "$dir/r2/summary.json")
    [ -n "$a" ] && [ "$a" = "$b" ] || { echo "energy budget differs after the restart: $a against $b"; exit 1; }
    echo "restart on 2 ranks: energy budget identical ($a)"
    ;;
  restart_allowed)
    # The same restart with a changed physics option and -restart_allow_changes runs on and says so.
    run -n 2 "$exe" "${opts[@]}" -shift_coefficient 2 -restart_allow_changes -restart "$dir/full/snapshots/snap_000050.h5" -output_dir "$dir/ra" > "$dir/ra.log"
    grep "restart with changed physics (-restart_allow_changes): -shift_coefficient 5 in the snapshot, 2 in this run" "$dir/ra.log"
    [ "$(wc -l < "$dir/ra/force.csv")" = 101 ] || { echo "the allowed restart did not run to the end"; exit 1; }
    ;;
  restart_other)
    for n in 1 3; do
      run -n $n "$exe" "${opts[@]}" -restart "$dir/full/snapshots/snap_000050.h5" -output_dir "$dir/r$n" > "$dir/r$n.log"
      grep "restart from" "$dir/r$n.log"
      echo -n "restart on $n ranks: " && compare "$dir/full/force.csv" "$dir/r$n/force.csv" 1e-6
    done
    ;;
  restart_older)
    # A snapshot written before the parameters added to version 2 later (wedge_depth,
    # ppe_gamma_dt) restarts with their defaults and continues the same run.
    cp "$dir/full/snapshots/snap_000050.h5" "$dir/older.h5"
    /usr/bin/python3 -c "import h5py, sys
f = h5py.File(sys.argv[1], 'r+')
for k in ('wedge_depth', 'ppe_gamma_dt'): del f.attrs[k]" "$dir/older.h5"
    run -n 2 "$exe" "${opts[@]}" -restart "$dir/older.h5" -output_dir "$dir/older" > "$dir/older.log"
    echo -n "restart from a file without the later attributes: " && compare "$dir/full/force.csv" "$dir/older/force.csv" 1e-6
    ;;
  restart_before_scheme)
    # Files written before -scheme and -consistent_wall_velocity were attributes ran the paper
    # scheme and, in the consistent scheme, rigid walls or (consistent_wall_slip 1) slip ones:
    # a restart of this run's (consistent, normal walls) snapshot so stripped must be refused,
    # naming what the file then says.
    for variant in paper slip; do
      cp "$dir/full/snapshots/snap_000050.h5" "$dir/before_$variant.h5"
      /usr/bin/python3 -c "import h5py, sys
f = h5py.File(sys.argv[1], 'r+')
del f.attrs['consistent_wall_velocity']
if sys.argv[2] == 'paper':
    del f.attrs['scheme']
else:
    f.attrs['consistent_wall_slip'] = 1.0" "$dir/before_$variant.h5" "$variant"
      want="-scheme paper in the snapshot, consistent in this run"
      [ "$variant" = slip ] && want="-consistent_wall_velocity slip in the snapshot, normal in this run"
      if run -n 1 "$exe" "${opts[@]}" -restart "$dir/before_$variant.h5" -output_dir "$dir/before_$variant" \
          > "$dir/before_$variant.log" 2>&1; then
        echo "restart from $dir/before_$variant.h5 was not refused"; exit 1
      fi
      grep -F -- "$want" "$dir/before_$variant.log" > /dev/null || { echo "no '$want' in $dir/before_$variant.log"; exit 1; }
      echo "a file without the $variant attributes: refused, the message names: $want"
    done
    ;;
  post)
    run -n 2 "$post" "$dir/full" | tee "$dir/post.log"
    awk '/max relative difference/ { found = 1; v = $(NF - 3) + 0; exit !(v <= 1e-10) } END { exit !found }' "$dir/post.log"
    for f in force_from_snapshots.csv wetted_width.csv; do [ -s "$dir/full/post/$f" ]; done
    ;;
  xdmf)
    /usr/bin/python3 "$src/tests/check_xdmf.py" "$dir/full/particles.xmf" 5
    ;;
  bad_files)
    head -c 3000 "$dir/full/snapshots/snap_000050.h5" > "$dir/truncated.h5"
    echo "not hdf5" > "$dir/text.h5"
    /usr/bin/python3 -c "import h5py, sys; h5py.File(sys.argv[1], 'w').create_dataset('x', data=[1.0, 2.0])" "$dir/foreign.h5"
    ;;
  bad_restart_keeps_output)
    rm -rf "$dir/keep" && mkdir -p "$dir/keep" && cp "$dir/full/force.csv" "$dir/keep/force.csv"
    if run -n 1 "$exe" "${opts[@]}" -restart "$dir/truncated.h5" -output_dir "$dir/keep" > "$dir/keep.log" 2>&1; then
      echo "the restart from a truncated file did not fail"; exit 1
    fi
    cmp "$dir/full/force.csv" "$dir/keep/force.csv" && echo "failed restart: force.csv left as it was"
    ;;
  *) echo "unknown mode $mode"; exit 2 ;;
esac
