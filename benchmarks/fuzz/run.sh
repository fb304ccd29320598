#!/bin/sh
# Reader fuzzing under AddressSanitizer and UndefinedBehaviorSanitizer:
# configures a build of its own with SULCUS_SANITIZE=ON (the whole library,
# about 15 minutes on two cores the first time), builds sulcus-fuzz and
# feeds MUTATIONS mutants of each seed of seeds.txt to its reader (see
# fuzz_readers.cc). Any sanitizer report stops the run with the report and
# leaves the input in WORK/FORMAT/; other findings are listed and kept in
# WORK/findings. Writes results.csv here (per seed: inputs, accepted,
# rejected, findings, mean and slowest milliseconds per input) and the
# whole log to WORK/log.txt.
#
#   benchmarks/fuzz/run.sh [MUTATIONS] [BUILD_DIR] [SEED]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
mutations=${1:-10000}
build=${2:-$top/build-fuzz}
seed=${3:-1}
work="$build/fuzz-work"

mkdir -p "$build"
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSULCUS_SANITIZE=ON \
  > "$build/configure.log"
cmake --build "$build" --target sulcus-fuzz -j 2 > "$build/build.log" 2>&1

# Leaks are not looked for: the readers hold no memory across inputs, and
# MPI's own allocations at exit would drown the report.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:allocator_may_return_null=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
rm -rf "$work"
mkdir -p "$work"
status=0
"$build/sulcus-fuzz" --mutations "$mutations" --seed "$seed" --timing \
  --work "$work" "$here/seeds.txt" > "$work/log.txt" 2>&1 || status=$?
grep -a '^finding' "$work/log.txt" || true
sed -n '/^format,/,$p' "$work/log.txt" > "$here/results.csv"
cat "$here/results.csv"
[ "$status" = 0 ] || { echo "sulcus-fuzz exited with $status; see $work/log.txt"; tail -n 40 "$work/log.txt"; }
exit "$status"
