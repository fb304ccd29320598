#!/bin/sh
# The explicit damped dynamics against the quasi-static Newton solver.
#
#  1. disk_smooth.csv: the coarse 2D disk on its smooth part (disk.prm,
#     t <= 0.3), Newton without pseudo-viscosity as the equilibrium, the
#     explicit run for each density and damping: wall time (median of
#     three runs) and the relative error of the elastic energy and of the
#     volume at t = 0.1, 0.2, 0.3.
#  2. ellipsoid_smooth.csv: the same on the 3D ellipsoid (ellipsoid.prm,
#     t <= 0.2), one run each.
#  3. ellipsoid_full.csv: the 3D ellipsoid to t = 1 with self-contact by
#     the explicit dynamics, one row per reported step (wall time, leapfrog
#     steps, stable step, contact share of ω², GI, min det F, contact
#     pairs, penetration, crossing faces); ellipsoid_full_summary.csv: the
#     totals, GI at the peer's times (0.32, 0.42, 0.53) and at t = 1.
#
#   [KEEP=DIR] benchmarks/explicit/run.sh [BUILD_DIR] [NP] [PARTS]   (PARTS: "1 2 3")
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
np=${2:-2}
parts=${3:-"1 2 3"}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# run PRM METHOD RHO GAMMA END OUT: one run, prints its wall time in s.
run() {
  sed -e "s/METHOD/$2/" -e "s/RHO/$3/" -e "s/GAMMA/$4/" -e "s/END/$5/" \
    "$1" > "$work/case.prm"
  rm -rf "$6"
  start=$(date +%s.%N)
  mpirun -np "$np" --oversubscribe "$build/sulcus" --output-dir "$6" \
    "$work/case.prm" > "$work/log" 2>&1 ||
    { echo "run failed ($2, rho $3, gamma $4):" >&2; tail -n 5 "$work/log" >&2; exit 1; }
  end=$(date +%s.%N)
  echo "$end - $start" | bc
}

median3() { printf '%s\n' "$@" | sort -g | sed -n 2p; }

# errors REFERENCE RUN TIMES: relative errors of elastic_energy and volume
# of RUN against REFERENCE at each of TIMES (statistics.csv of both).
errors() {
  python3 - "$1/statistics.csv" "$2/statistics.csv" "$3" <<'PY'
import csv, sys
def rows(f): return {round(float(r['t']), 9): r for r in csv.DictReader(open(f))}
ref, run = rows(sys.argv[1]), rows(sys.argv[2])
out = []
for t in sys.argv[3].split():
    a, b = ref[round(float(t), 9)], run[round(float(t), 9)]
    for k in ('elastic_energy', 'volume'):
        out.append('%.3e' % (float(b[k]) / float(a[k]) - 1.))
print(','.join(out))
PY
}

if echo "$parts" | grep -q 1; then
  csv="$here/disk_smooth.csv"
  echo "method,density,damping,wall_s,explicit_steps,dE_0.1,dV_0.1,dE_0.2,dV_0.2,dE_0.3,dV_0.3" > "$csv"
  w1=$(run "$here/disk.prm" quasi-static 0.01 10 0.3 "$work/qs")
  w2=$(run "$here/disk.prm" quasi-static 0.01 10 0.3 "$work/qs")
  w3=$(run "$here/disk.prm" quasi-static 0.01 10 0.3 "$work/qs")
  echo "quasi-static,,,$(median3 "$w1" "$w2" "$w3"),0,0,0,0,0,0,0" >> "$csv"
  for rho in 0.01 0.001; do
    for gamma in 5 10 20 40; do
      w1=$(run "$here/disk.prm" explicit $rho $gamma 0.3 "$work/ex")
      w2=$(run "$here/disk.prm" explicit $rho $gamma 0.3 "$work/ex")
      w3=$(run "$here/disk.prm" explicit $rho $gamma 0.3 "$work/ex")
      steps=$(awk -F, 'NR > 1 { s += $2 } END { print s }' "$work/ex/explicit.csv")
      echo "explicit,$rho,$gamma,$(median3 "$w1" "$w2" "$w3"),$steps,$(errors "$work/qs" "$work/ex" "0.1 0.2 0.3")" >> "$csv"
      tail -n 1 "$csv"
    done
  done
fi

if echo "$parts" | grep -q 2; then
  csv="$here/ellipsoid_smooth.csv"
  echo "method,density,damping,wall_s,explicit_steps,dE_0.1,dV_0.1,dE_0.2,dV_0.2" > "$csv"
  w=$(run "$here/ellipsoid.prm" quasi-static 0.01 10 0.2 "$work/qs3")
  echo "quasi-static,,,$w,0,0,0,0,0" >> "$csv"
  for rho in 0.01 0.001; do
    w=$(run "$here/ellipsoid.prm" explicit $rho 10 0.2 "$work/ex3")
    steps=$(awk -F, 'NR > 1 { s += $2 } END { print s }' "$work/ex3/explicit.csv")
    echo "explicit,$rho,10,$w,$steps,$(errors "$work/qs3" "$work/ex3" "0.1 0.2")" >> "$csv"
    tail -n 1 "$csv"
  done
fi

if echo "$parts" | grep -q 3; then
  # KEEP=DIR keeps the run's output (solution, surfaces) in DIR.
  full=${KEEP:-$work/full}
  w=$(run "$here/ellipsoid.prm" explicit 0.01 10 1 "$full")
  python3 - "$full" "$w" "$np" "$here/ellipsoid_full.csv" \
    "$here/ellipsoid_full_summary.csv" <<'PY'
import csv, sys
d, wall, np, per_step, summary = sys.argv[1:6]
wall = float(wall)
rows = list(csv.DictReader(open(d + '/statistics.csv')))
ex = {round(float(r['t']), 6): r for r in csv.DictReader(open(d + '/explicit.csv'))}
def gi(t):
    return min(rows, key=lambda r: abs(float(r['t']) - t))['gyrification_index']
def largest(k):
    return max(float(r[k] or 0) for r in rows)
with open(per_step, 'w') as out:
    out.write('t,wall_s,explicit_steps,stable_step,omega_max,coupling_share,'
              'kinetic_ratio,cutbacks,gyrification_index,min_J,contact_pairs,'
              'max_relative_penetration,self_intersections\n')
    for r in rows[1:]:
        e = ex[round(float(r['t']), 6)]
        out.write(','.join([r['t'], r['wall_time_s'], e['steps'],
                            e['stable_step'], e['omega_max'],
                            e['coupling_share'], e['kinetic_ratio'],
                            e['cutbacks'], r['gyrification_index'], r['min_J'],
                            r['contact_pairs'], r['max_relative_penetration'],
                            r['self_intersections']]) + '\n')
with open(summary, 'w') as out:
    out.write('np,wall_s,explicit_steps,cutbacks,GI_0.32,GI_0.42,GI_0.53,'
              'GI_1,max_self_intersections,max_relative_penetration,min_J\n')
    out.write('%s,%.1f,%d,%d,%s,%s,%s,%s,%d,%.4f,%.3f\n' % (
        np, wall, sum(int(e['steps']) for e in ex.values()),
        sum(int(e['cutbacks']) for e in ex.values()), gi(0.32), gi(0.42),
        gi(0.53), gi(1.0), largest('self_intersections'),
        largest('max_relative_penetration'),
        min(float(r['min_J']) for r in rows)))
PY
  cat "$here/ellipsoid_full_summary.csv"
fi
