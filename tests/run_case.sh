#!/bin/sh
# Runs one parameter-file test case of sulcus and writes the file "output"
# that deal.II's test harness compares with NAME.output.
#
#   run_case.sh SULCUS NAME.prm
#
# A case with NAME.mpirun=N.output is started by the harness under mpirun
# with N ranks: every rank runs this script, rank 0 collects the output and
# the others only take part in the run.
#
# Lines of NAME.prm of the form "# test: KEY = VALUE" set
#   exit = N    the expected exit code (default 0; 2 bad input, 3 failure)
#   columns = a,b,c   the statistics.csv columns to compare (default: all
#               but wall_time_s)
#   screen = REGEX   also keep the screen lines that match REGEX (grep -E)
#   options = ...    more command-line options (e.g. --mesh-only)
#   refinements = 2 3 4   run the case once per value of "Global
#               refinements" and write, for each, the last row of the
#               columns and the observed orders log2(e_coarse / e_fine) of
#               the columns whose name ends in _error (a convergence table)
# The output holds the exit code, the error line (with the directory of the
# case removed), and statistics.csv with numbers rounded to 9 significant
# digits and |x| < 1e-10 written as 0, so that it is deterministic.
exe="$1"
prm="$2"
# Mesh files of a case are named through these (see tests/mesh).
export SULCUS_TEST_DIR="$(dirname "$prm")"
[ -n "$3" ] && export SULCUS_DATA_DIR="$3"
key() { sed -n "s/^# *test: *$1 *= *\(.*\)$/\1/p" "$prm" | head -n 1; }
expect=$(key exit); expect=${expect:-0}
columns=$(key columns)
refinements=$(key refinements)
screen=$(key screen)
options=$(key options)

# The MPI rank of this process (Open MPI, PMIx or MPICH); sulcus started
# from here joins the same MPI job.
rank=${OMPI_COMM_WORLD_RANK:-${PMIX_RANK:-${PMI_RANK:-0}}}
if [ "$rank" != 0 ]; then
  "$exe" $options --output-dir results "$prm" > /dev/null 2>&1
  [ "$?" = "$expect" ] && exit 0
  exit 1
fi

rm -rf results output

# A convergence table: one run per refinement level.
if [ -n "$refinements" ]; then
  : > table.csv
  for r in $refinements; do
    sed "s/set Global refinements *= *[0-9]*/set Global refinements = $r/" \
      "$prm" > level.prm
    rm -rf results
    "$exe" --output-dir results level.prm > screen.log 2>&1 || {
      echo "refinement $r failed:"; cat screen.log; exit 1; }
    awk -F, -v want="$columns" -v r="$r" '
      NR == 1 { for (i = 1; i <= NF; ++i) name[i] = $i; n = NF }
      END {
        m = split(want, w, ",")
        line = "refinements=" r
        for (j = 1; j <= m; ++j)
          for (i = 1; i <= n; ++i)
            if (name[i] == w[j]) line = line "," w[j] "=" last[i]
        print line
      }
      NR > 1 { for (i = 1; i <= NF; ++i) last[i] = $i }' \
      results/statistics.csv >> table.csv
  done
  awk -F, '
    {
      printf "%s", $1
      for (i = 2; i <= NF; ++i) {
        split($i, kv, "=")
        printf ",%s=%.4g", kv[1], kv[2]
        if (kv[1] ~ /_error$/ && NR > 1 && kv[2] > 0)
          printf ",order=%.2f", log(prev[i] / kv[2]) / log(2)
        prev[i] = kv[2]
      }
      printf "\n"
    }' table.csv > output
  exit 0
fi

"$exe" $options --output-dir results "$prm" > screen.log 2>&1
code=$?

dir=$(dirname "$prm")/
{
  echo "exit code $code"
  grep '^sulcus: error:' screen.log | sed "s|$dir||g"
  if [ -n "$screen" ]; then
    grep -E "$screen" screen.log | grep -v 'timing' | sed "s|$dir||g"
  fi
  if [ -f results/statistics.csv ]; then
    awk -F, -v want="$columns" '
      NR == 1 {
        n = split(want, w, ",")
        for (i = 1; i <= NF; ++i) {
          keep[i] = (n == 0) ? ($i != "wall_time_s") : 0
          for (j = 1; j <= n; ++j) if ($i == w[j]) keep[i] = 1
        }
      }
      {
        line = ""
        for (i = 1; i <= NF; ++i) if (keep[i]) {
          v = $i
          if (NR > 1) {
            x = v + 0
            v = (x < 1e-10 && x > -1e-10) ? "0" : sprintf("%.9g", x)
          }
          line = line (line == "" ? "" : ",") v
        }
        print line
      }' results/statistics.csv
  fi
} > output

if [ "$code" != "$expect" ]; then
  echo "expected exit code $expect, got $code; screen output:"
  cat screen.log
  exit 1
fi
exit 0
