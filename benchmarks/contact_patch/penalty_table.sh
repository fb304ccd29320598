#!/bin/sh
# The contact patch test (tests/physics/contact_patch_2d.prm) for a range
# of penalty factors κ: the penetration into the skin and the contact
# pressure against the one-dimensional exact solution (exact.py), and the
# Newton iterations of the run.
#
#   benchmarks/contact_patch/penalty_table.sh BUILD_DIR
set -e
build=${1:-build}
here=$(cd "$(dirname "$0")" && pwd)
case=$here/../../tests/physics/contact_patch_2d.prm
work=$(mktemp -d)
echo "| κ | penetration (computed) | penetration (exact) | relative error | δ−φ over a | Newton iterations |"
echo "|---|---|---|---|---|---|"
for kappa in 1 10 100 1000; do
  sed "s/^subsection Contact$//" "$case" > "$work/case.prm"
  printf 'subsection Contact\n  set Penalty factor = %s\nend\n' "$kappa" >> "$work/case.prm"
  "$build/sulcus" --output-dir "$work/out" "$work/case.prm" > "$work/log" 2>&1
  exact=$(python3 "$here/exact.py" 1.05 1 1 5 "$kappa" 0.0625 0.0125 0.0125 | sed -n 's/^penetration //p')
  python3 - "$work/out/statistics.csv" "$exact" "$kappa" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
pen = float(rows[-1]["max_penetration"])
exact = float(sys.argv[2])
newton = sum(int(r["newton_iterations"]) for r in rows)
print(f"| {sys.argv[3]} | {pen:.6e} | {exact:.6e} | {abs(pen - exact) / exact:.1e} | "
      f"{float(rows[-1]['max_relative_penetration']):.2e} | {newton} |")
PY
done
rm -rf "$work"
