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
#   restart = K   run the case straight through, then again stopped after
#               step K (--stop-after-step K) and resumed from its
#               checkpoint (--resume); the output says whether the resumed
#               statistics.csv equals the straight one (all but
#               wall_time_s): identical, or equal to 1e-9 relative (an
#               adapted mesh read back numbers its cells in another order:
#               sums in another order; a pre-strain read back differs by
#               round-off), with 1e-15 absolute for the values that are
#               round-off themselves (the support reaction of a free body,
#               about 1e-7), then holds the resumed run's
#               output as usual. The case must write a checkpoint at step
#               K in both runs (Checkpoint/Steps between checkpoints), since
#               a checkpoint rebuilds the contact lists and the system.
#   scale = NAME*FACTOR,...   write column NAME multiplied by FACTOR (its
#               header NAME*FACTOR): the harness's absolute tolerance of
#               1e-6 would let any value below it pass, so a column that
#               matters at that size is scaled up to be compared
#   bound = NAME<LIMIT,...   write whether |NAME| < LIMIT in every row of
#               statistics.csv ("holds", or "fails" with the largest):
#               for a value that must vanish to round-off, whose digits
#               cannot be frozen
#   files = A B   also write these files of the output folder, each after a
#               line "== NAME": text files as they are (but the line with
#               the date deal.II writes into them), .h5 files as the list
#               of their datasets and shapes (h5ls -r)
# The output holds the exit code, the error line (with the directory of the
# case removed and that of the brain data written as ${SULCUS_DATA_DIR}), and statistics.csv with numbers rounded to 9 significant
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
restart=$(key restart)
files=$(key files)
scale=$(key scale)
bound=$(key bound)

# The straight run and the stopped one of a restart case (every rank runs
# them; the resumed run is the case's own run below).
# Only rank 0 keeps the logs ($1 and $2).
restart_runs() {
  [ -z "$restart" ] && return 0
  "$exe" $options --output-dir straight "$prm" > "$1" 2>&1 &&
  "$exe" $options --output-dir results --stop-after-step "$restart" "$prm" \
    > "$2" 2>&1
}
resume=
[ -n "$restart" ] && resume="--resume results"

# The MPI rank of this process (Open MPI, PMIx or MPICH); sulcus started
# from here joins the same MPI job.
rank=${OMPI_COMM_WORLD_RANK:-${PMIX_RANK:-${PMI_RANK:-0}}}
if [ "$rank" != 0 ]; then
  restart_runs /dev/null /dev/null || exit 1
  "$exe" $options $resume --output-dir results "$prm" > /dev/null 2>&1
  [ "$?" = "$expect" ] && exit 0
  exit 1
fi

rm -rf results straight output
restart_runs straight.log stopped.log || {
  echo "the straight or the stopped run of the restart case failed:"
  cat straight.log stopped.log 2> /dev/null; exit 1; }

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

"$exe" $options $resume --output-dir results "$prm" > screen.log 2>&1
code=$?

dir=$(dirname "$prm")/
# The directories of the case and of the brain data, which name the machine.
strip_dirs() {
  if [ -n "$SULCUS_DATA_DIR" ]; then
    sed -e "s|$dir||g" -e "s|$SULCUS_DATA_DIR/|\${SULCUS_DATA_DIR}/|g"
  else
    sed "s|$dir||g"
  fi
}
{
  echo "exit code $code"
  if [ -n "$restart" ]; then
    # Column by name, so that the comparison does not depend on the order.
    strip() { awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i)
                                   if ($i == "wall_time_s") w = i }
                       { line = ""
                         for (i = 1; i <= NF; ++i) if (i != w)
                           line = line "," $i
                         print line }' "$1"; }
    strip straight/statistics.csv > straight.csv
    strip results/statistics.csv > resumed.csv
    if cmp -s straight.csv resumed.csv; then
      echo "resumed after step $restart: statistics identical to the" \
        "straight run ($(($(wc -l < resumed.csv) - 1)) rows)"
    elif paste -d '|' straight.csv resumed.csv | awk -F'|' '
        { n = split($1, a, ","); m = split($2, b, ",")
          if (n != m) exit 1
          for (i = 1; i <= n; ++i) if (a[i] != b[i]) {
            x = a[i] + 0; y = b[i] + 0
            s = (x < 0 ? -x : x) > (y < 0 ? -y : y) ? x : y
            d = x - y
            if ((d < 0 ? -d : d) > 1e-9 * (s < 0 ? -s : s) + 1e-15) exit 1 } }'
    then
      echo "resumed after step $restart: statistics equal to the straight" \
        "run to 1e-9 relative ($(($(wc -l < resumed.csv) - 1)) rows)"
    else
      echo "resumed after step $restart: statistics differ from the" \
        "straight run:"
      diff straight.csv resumed.csv | head -n 20
    fi
  fi
  grep '^sulcus: error:' screen.log | strip_dirs
  if [ -n "$screen" ]; then
    grep -E "$screen" screen.log | grep -v 'timing' | strip_dirs
  fi
  if [ -f results/statistics.csv ]; then
    awk -F, -v want="$columns" -v scale="$scale" -v bound="$bound" '
      NR == 1 {
        n = split(want, w, ",")
        ns = split(scale, sc, ",")
        for (i = 1; i <= NF; ++i) {
          keep[i] = (n == 0) ? ($i != "wall_time_s") : 0
          for (j = 1; j <= n; ++j) if ($i == w[j]) keep[i] = 1
          factor[i] = 1
          for (j = 1; j <= ns; ++j) {
            split(sc[j], f, "*")
            if ($i == f[1]) { factor[i] = f[2] + 0; name[i] = $i "*" f[2] }
          }
        }
        nb = split(bound, bo, ",")
        for (j = 1; j <= nb; ++j) {
          split(bo[j], b, "<"); bname[j] = b[1]; blimit[j] = b[2]
          bcol[j] = 0; largest[j] = 0
          for (i = 1; i <= NF; ++i) if ($i == b[1]) bcol[j] = i
        }
      }
      {
        line = ""
        for (i = 1; i <= NF; ++i) if (keep[i]) {
          v = (NR == 1 && name[i] != "") ? name[i] : $i
          if (NR > 1) {
            x = factor[i] * v
            v = (x < 1e-10 && x > -1e-10) ? "0" : sprintf("%.9g", x)
          }
          line = line (line == "" ? "" : ",") v
        }
        print line
        if (NR > 1)
          for (j = 1; j <= nb; ++j) if (bcol[j]) {
            x = $(bcol[j]) + 0; x = x < 0 ? -x : x
            if (x > largest[j]) largest[j] = x
          }
      }
      END {
        for (j = 1; j <= nb; ++j)
          if (!bcol[j]) print "bound " bname[j] ": no such column"
          else if (largest[j] < blimit[j] + 0)
            print "bound |" bname[j] "| < " blimit[j] " in every row: holds"
          else
            print "bound |" bname[j] "| < " blimit[j] " in every row: fails" \
              " (largest " largest[j] ")"
      }' results/statistics.csv
  fi
  for f in $files; do
    echo "== $f"
    case "$f" in
      *.h5) h5ls -r "results/$f" ;;
      # The creation date in deal.II's headers changes from run to run.
      *) grep -v 'generated by the deal.II library' "results/$f" ;;
    esac
  done
} > output

if [ "$code" != "$expect" ]; then
  echo "expected exit code $expect, got $code; screen output:"
  cat screen.log
  exit 1
fi
exit 0
