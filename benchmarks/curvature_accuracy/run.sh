#!/bin/sh
# Accuracy of the curvature estimators on analytic surfaces under
# refinement: sphere, ellipsoid, torus, cylinder; regular, jittered and
# marching-tetrahedra meshes; jet2, jet3 (3 rings, the default) and the
# cotangent formulas. Writes results.csv (one row per mesh) and
# convergence.png next to this script.
#
#   benchmarks/curvature_accuracy/run.sh [BUILD_DIR]
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
morph="$build/sulcus-morph"

echo "surface,mesh,method,level,n_vertices,h,H_rms,H_rms_order,H_max,K_rms,K_rms_order,K_max,SI_rms,SI_max" \
  > "$here/results.csv"
# One row per level: SHAPE,MESH,LABEL, then the columns of "accuracy".
rows() { awk -v s="$1" -v m="$2" -v e="$3" '!/^#/ {
           printf "%s,%s,%s", s, m, e
           for (i = 1; i <= NF; ++i) printf ",%s", $i
           printf "\n" }' >> "$here/results.csv"; }
for shape in sphere ellipsoid torus cylinder; do
  for mesh in regular jittered marching; do
    levels=0,1,2,3,4; [ $mesh = marching ] && levels=0,1,2,3
    for method in jet2 jet3 cotangent; do
      "$morph" accuracy $shape --mesh $mesh --method $method --levels $levels \
        | rows $shape $mesh $method
    done
  done
done
# The fit's neighbourhood on the hard case: 2 rings instead of the default 3.
for method in jet2 jet3; do
  "$morph" accuracy ellipsoid --mesh marching --method $method --rings 2 \
    --levels 0,1,2,3 | rows ellipsoid marching ${method}_rings2
done

if command -v gnuplot > /dev/null; then
  gnuplot <<GP
set terminal png size 1200,500
set output '$here/convergence.png'
set datafile separator ','
set multiplot layout 1,2
set logscale xy
set xlabel 'mean edge length h'
set ylabel 'RMS error of H'
set key bottom right
set grid
set title 'ellipsoid, marching-tetrahedra meshes'
plot for [e in "jet2 jet3 cotangent"] \
  '< grep "^ellipsoid,marching,'.e.'," $here/results.csv' using 6:7 with linespoints lw 2 title e, \
  x**2 dt 2 lc rgb 'black' title 'h^2', x dt 3 lc rgb 'black' title 'h'
set title 'torus, jittered meshes'
plot for [e in "jet2 jet3 cotangent"] \
  '< grep "^torus,jittered,'.e.'," $here/results.csv' using 6:7 with linespoints lw 2 title e, \
  x**2 dt 2 lc rgb 'black' title 'h^2', x dt 3 lc rgb 'black' title 'h'
unset multiplot
GP
fi
