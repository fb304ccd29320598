#!/bin/sh
# Runs one sulcus-morph test case and writes the file "output" that deal.II's
# test harness compares with NAME.output.
#
#   run_morph_case.sh SULCUS_MORPH NAME.prm DATA_DIR
#
# NAME.prm is not a parameter file but the case's description, in lines
#   # test: args = SUBCOMMAND ARGS...   the sulcus-morph command line; @HERE@
#                  is the folder of NAME.prm, @DATA@ the folder of the real
#                  brain surfaces (SULCUS_DATA_DIR)
#   # test: exit = N                    the expected exit code (default 0)
#   # test: show = FILE                 a file the command writes (in the
#                  working folder): its first 6 lines and its line count are
#                  appended to the output
#   # test: digits = N                  significant digits of the numbers
#                  (default 6; fewer for results of long iterations on
#                  real brains, whose last digits follow the machine's
#                  floating point)
#   # test: setup = SUBCOMMAND ARGS...  an earlier sulcus-morph command whose
#                  files (in the working folder) the case reads, e.g. a
#                  sampled analytic surface; several setup lines run in order
#   # test: script = FILE.sh             instead of args: a shell script (in
#                  the folder of NAME.prm) run as FILE.sh SULCUS_MORPH DATA_DIR,
#                  for a case that compares several commands' results
# The output holds the exit code, the error and warning lines (folders
# removed), and standard output with a JSON object split into one member a
# line; every number is rounded to 6 significant digits (or N), so that the
# comparison does not depend on the last bits of floating point.
exe="$1"
prm="$2"
data="$3"
here=$(cd "$(dirname "$prm")" && pwd)
key() { sed -n "s/^# *test: *$1 *= *\(.*\)$/\1/p" "$prm" | head -n 1; }
expect=$(key exit); expect=${expect:-0}
args=$(key args | sed -e "s|@HERE@|$here|g" -e "s|@DATA@|$data|g")

# Every setup line, in order.
sed -n "s/^# *test: *setup *= *\(.*\)$/\1/p" "$prm" | sed -e "s|@HERE@|$here|g" -e "s|@DATA@|$data|g" > setup.list
while read -r setup; do
  # shellcheck disable=SC2086 # the arguments are split on purpose
  if ! "$exe" $setup > setup.log 2>&1; then
    echo "setup command failed: $setup"; cat setup.log; exit 1
  fi
done < setup.list
script=$(key script)
if [ -n "$script" ]; then
  sh "$here/$script" "$exe" "$data" > stdout.log 2> stderr.log
else
  # shellcheck disable=SC2086
  "$exe" $args > stdout.log 2> stderr.log
fi
code=$?

digits=$(key digits); digits=${digits:-6}
round() {
  perl -pe 's/(?<![\w.])(-?\d+\.?\d*(?:[eE][-+]?\d+)?)(?![\w.])/sprintf("%.'"$digits"'g", $1)/ge'
}
{
  echo "exit code $code"
  grep '^sulcus-morph: \(error\|warning\):' stderr.log \
    | sed -e "s|$here/||g" -e "s|$data/||g"
  sed -e 's/,"/,\n"/g' -e "s|$here/||g" -e "s|$data/||g" stdout.log | round
  show=$(key show)
  if [ -n "$show" ]; then
    echo "$show: $(wc -l < "$show") lines"
    head -n 6 "$show" | round
  fi
} > output

if [ "$code" != "$expect" ]; then
  echo "expected exit code $expect, got $code; output:"
  cat stdout.log stderr.log
  exit 1
fi
exit 0
