#!/bin/sh
# Speed and memory of sulcus-morph stats (topology, curvature, histograms,
# convex hull, sulcal depth) against mesh size, on one core.
#
#   benchmarks/morph_speed/run.sh [BUILD_DIR]
#
# Surfaces: jittered tori (levels 4, 5, 6: 65k, 262k and 1.05M faces) and
# noisy icospheres (levels 5, 6, 7: 82k, 328k, 1.31M faces; every vertex
# moved along the normal by up to 0.3 mean edge lengths, so that most
# vertices are on the convex hull: the hard case for the hull). Each case
# runs 3 times; results.csv holds the medians, with the curvature time of
# each estimator and its ratio to the cotangent formulas measured in the
# same run. Writes results.csv and speed.png next to this script.
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
morph="$build/sulcus-morph"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1

median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
field() { tr ',{}' '\n\n\n' | sed -n "s/^\"$1\":\(.*\)$/\1/p" | head -n 1; }
# A timing: a key of the "seconds" object, which ends the JSON.
timing() { sed 's/.*"seconds"://' | field "$1"; }

echo "surface,faces,read_s,topology_s,curvature_jet3_s,curvature_jet2_s,curvature_cotangent_s,jet3_over_cotangent,histograms_s,hull_s,depth_s,curvature_plus_statistics_s,max_rss_mb" \
  > "$here/results.csv"
for shape in torus sphere; do
  levels="4 5 6"; [ $shape = sphere ] && levels="5 6 7"
  for level in $levels; do
    file="$work/$shape$level.ply"
    if [ $shape = torus ]; then
      "$morph" sample torus --mesh jittered --level $level --out "$file" > /dev/null
    else
      "$morph" sample sphere --mesh regular --noise 0.3 --level $level --out "$file" > /dev/null
    fi
    for run in 1 2 3; do
      for method in jet3 jet2 cotangent; do
        taskset -c 0 "$morph" stats "$file" --method $method --json --timings \
          > "$work/$method.$run.json"
      done
    done
    get() { for run in 1 2 3; do timing "$2" < "$work/$1.$run.json"; done | median; }
    faces=$(field n_faces < "$work/jet3.1.json")
    read_s=$(get jet3 read); topo=$(get jet3 topology)
    c3=$(get jet3 curvature); c2=$(get jet2 curvature); cc=$(get cotangent curvature)
    hist=$(get jet3 histograms); hull=$(get jet3 hull); depth=$(get jet3 depth)
    rss=$(get jet3 max_rss_mb)
    total=$(echo "$topo $c3 $hist $hull $depth" | awk '{ print $1 + $2 + $3 + $4 + $5 }')
    ratio=$(echo "$c3 $cc" | awk '{ printf "%.2f", $1 / $2 }')
    echo "$shape,$faces,$read_s,$topo,$c3,$c2,$cc,$ratio,$hist,$hull,$depth,$total,$rss" \
      | tee -a "$here/results.csv"
  done
done

if command -v gnuplot > /dev/null; then
  gnuplot <<GP
set terminal png size 900,600
set output '$here/speed.png'
set datafile separator ','
set logscale xy
set xlabel 'faces'
set ylabel 'seconds (median of 3, one core)'
set key top left
set grid
plot '< grep ^torus $here/results.csv' using 2:12 with linespoints lw 2 title 'torus: topology + curvature + statistics', \
     '< grep ^sphere $here/results.csv' using 2:12 with linespoints lw 2 title 'noisy sphere: topology + curvature + statistics', \
     '< grep ^torus $here/results.csv' using 2:5 with linespoints title 'torus: jet3 curvature', \
     '< grep ^sphere $here/results.csv' using 2:10 with linespoints title 'noisy sphere: convex hull', \
     5 with lines dt 2 lc rgb 'black' title '5 s'
GP
fi
