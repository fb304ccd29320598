#!/bin/sh
# Strong scaling on this machine: the quasi-static solver (ellipsoid_3d.prm,
# 57,525 DoFs, CG + ML AMG, Newton with the energy globalisation) to
# t = 0.1 and the explicit solver (ellipsoid_3d_explicit.prm, with
# self-contact) to t = 0.05, each on NPS ranks, RUNS times; no solution
# output. Writes sections.csv (every timer section of every run: case, np,
# run, section, calls, seconds) and results.csv (per case and np: the
# medians of the total and of each section over the runs, and the speed-up
# against the first np measured in the same invocation). doc/scaling.md
# explains the numbers.
#
#   benchmarks/scaling/run.sh [BUILD_DIR] [RUNS] [NPS]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
runs=${2:-3}
nps=${3:-"1 2"}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

prepare() { # case file end_time
  sed -e "/^subsection Time integration/a\\
  set End time = $3" -e '/^ *set End time *= *0\.95/d' \
      -e 's/^\( *set Interval *=\).*/\1 0/' \
      "$top/parameter_files/$2" > "$work/$1.prm"
  printf 'subsection Output\n  set Write solution = false\nend\n' \
    >> "$work/$1.prm"
}
prepare quasi_static ellipsoid_3d.prm 0.1
prepare explicit ellipsoid_3d_explicit.prm 0.05

echo "case,np,run,section,calls,seconds" > "$here/sections.csv"
for case in quasi_static explicit; do
  for np in $nps; do
    r=1
    while [ "$r" -le "$runs" ]; do
      rm -rf "$work/out"
      mpirun -np "$np" "$build/sulcus" --output-dir "$work/out" \
        "$work/$case.prm" > "$work/screen.log" 2>&1 ||
        { echo "$case np=$np failed:"; tail -n 20 "$work/screen.log"; exit 1; }
      awk -F'|' -f "$top/benchmarks/timer_sections.awk" "$work/screen.log" |
        sed "s/^/$case,$np,$r,/" >> "$here/sections.csv"
      r=$((r + 1))
    done
  done
done

# Medians per case, np and section; speed-up against the first np.
awk -F, -v first="${nps%% *}" '
  NR > 1 { key = $1 "," $2 "," $4; v[key, ++n[key]] = $6; calls[key] = $5
           if (!(($1 "," $4) in seen)) { seen[$1 "," $4] = 1; order[++m] = $1 "," $4 }
           if (!($2 in nps)) { nps[$2] = 1; nplist[++q] = $2 } }
  function median(key,   i, j, t, a, c) {
    c = n[key]; for (i = 1; i <= c; ++i) a[i] = v[key, i]
    for (i = 1; i <= c; ++i) for (j = i + 1; j <= c; ++j)
      if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
    return a[int((c + 1) / 2)] }
  END {
    print "case,section,np,calls,median_s,speedup"
    for (k = 1; k <= m; ++k) {
      split(order[k], cs, ",")
      base = cs[1] "," first "," cs[2]
      for (p = 1; p <= q; ++p) {
        key = cs[1] "," nplist[p] "," cs[2]
        if (!(key in n)) continue
        s = median(key); b = (base in n) ? median(base) : 0
        printf "%s,%s,%s,%s,%.4g,%s\n", cs[1], cs[2], nplist[p], calls[key], s,
          (b > 0 && s > 0) ? sprintf("%.3f", b / s) : ""
      }
    }
  }' "$here/sections.csv" > "$here/results.csv"
cat "$here/results.csv"
