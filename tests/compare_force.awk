# Two force.csv files of runs that must give the same answer: the largest relative
# difference of Fy (column 3) row by row, floored at 1e-12 of the largest |Fy|. Fails unless
# both have the same rows and the difference is within tol. Variables: tol, label.
FNR == 1 { next }
NR == FNR { f[FNR] = $3; m = ($3 > m ? $3 : (-$3 > m ? -$3 : m)); next }
{ d = $3 - f[FNR]; d = d < 0 ? -d : d; r = f[FNR] < 0 ? -f[FNR] : f[FNR];
  if (r < 1e-12 * m) r = 1e-12 * m; if (d / r > worst) worst = d / r; rows++ }
END { printf "%s: %d rows, max relative difference of Fy %.3e (tolerance %g)\n", label, rows, worst, tol;
      exit !(rows > 0 && rows == FNR - 1 && worst <= tol) }
