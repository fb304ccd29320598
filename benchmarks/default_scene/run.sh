#!/bin/sh
# Where the time of the default scene goes: runs parameter_files/default.prm
# (the 2D disk with self-contact, direct solver) on two ranks, as
# ./setup.sh run does, to t = 1 and
# writes timers.csv here: each timer section with its calls, wall time and
# time per call, and the run's totals (steps, Newton iterations, cut-backs)
# from its statistics.csv. With --from DIR, reads a finished run's output
# folder instead (./setup.sh run leaves one in output/default).
#
#   benchmarks/default_scene/run.sh [BUILD_DIR | --from DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
if [ "${1:-}" = "--from" ]; then
  out=$2
else
  build=${1:-$top/build}
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
    mpirun -np 2 --oversubscribe "$build/sulcus" --output-dir "$out" \
    "$top/parameter_files/default.prm" > /dev/null
fi
{
  echo "section,calls,wall_s,per_call_ms"
  awk -F'|' -f "$top/benchmarks/timer_sections.awk" "$out/log.txt" |
    awk -F, '{ printf "%s,%s,%s,%.6g\n", $1, $2, $3, 1000 * $3 / $2 }'
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    { n += $(c["newton_iterations"]); b += $(c["cutbacks"]); s = NR - 2
      gi = $(c["gyrification_index"]) }
    END { print "steps," s ",,"; print "newton_iterations," n ",,"
          print "cutbacks," b ",,"; print "gyrification_index_end,," gi "," }' \
    "$out/statistics.csv"
} > "$here/timers.csv"
cat "$here/timers.csv"
